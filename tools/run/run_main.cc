// imp_run: the main job of the distributed system. Starts the five processes (plant,
// force_sensor, joint_io, trajectory_generator, impedance_controller) for the paper's
// experiment, waits until every one has matched its peers, sends the run command, scores the
// ControllerState stream, stops them, and prints the same table and JSON as imp_reproduce.
//
// Subscribes  imp/controller_state (ControllerState), imp/diagnostics (Diagnostics).
// Publishes   imp/mode_command (ModeCommand kRun to "*").

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "experiment/run_report.h"
#include "imp/contract/qos_profile.h"
#include "imp/contract/topics.h"
#include "imp/error.h"
#include "imp/transport/transport.h"
#include "record/recording_gaps.h"
#include "run/child_process.h"
#include "run/launch_plan.h"
#include "run/recorder_child.h"
#include "run/status_file.h"
#include "runtime/cli.h"
#include "runtime/cpu_idle_poll.h"
#include "runtime/periodic_clock.h"
#include "runtime/stall_probe.h"
#include "runtime/stop_signal.h"
#include "score/state_score.h"
#include "wire/convert.h"
#include "wire/inbound.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;
namespace tp = imp::transport;

constexpr const char* kUsage = R"(usage: imp_run [options]
  --config FILE        system configuration (default: deploy/config/paper_experiment.yaml)
  --qos FILE           QoS file (default: qos.yaml beside the configuration)
  --profile NAME       plant profile (ideal, rig or a path; default: the configuration's)
  --law LAW            pd, tanhd, hogan or all (default: all)
  --clock MODE         lockstep (default) or wall
  --vendor NAME        fastdds or cyclone for every process (default: fastdds)
  --vendors LIST       per process, e.g. plant=cyclone,force_sensor=cyclone
  --domain N           DDS domain id (default: 0)
  --logs DIR           one log per process and law (default: a fresh folder under /tmp)
  --json               also print one JSON object per run
  --timeout S          give up on a run after S seconds (default: 600)
  --pause NAME@T:D     fault injection: freeze process NAME (SIGSTOP) T s after the run
                       command, for D s, then continue it (SIGCONT)
  --kill NAME@T        fault injection: SIGKILL process NAME T s after the run command; the
                       run then lasts timing.duration_s of wall time and is judged by the
                       plant's ground truth (fault_* fields in the JSON)
  --restart NAME@T     after --kill: start process NAME again T s after the run command
  --rearm T            send ModeCommand run again (an explicit re-arm) T s after the run
                       command, or as soon after as a restarted process is ready
  --at T:COMMAND       fault injection: run /bin/sh -c COMMAND T s after the run command
                       (repeatable; e.g. a link cut); the first one is the fault's instant
  --interface ADDR     own DDS participant on this IPv4 interface only (spread systems)
  --peer ADDR          own unicast discovery peer on another host (repeatable)
  --multicast          with --interface: multicast discovery too
  --discovery-server IPV4:PORT
                       own discovery through this server only (repeatable)
  --launch FILE        how to start each process (wrappers, extra options; see launch_plan.h)
  --status-file PATH   keep the state of the run (phase, each process's mode) in PATH
  --record FILE        record every topic with imp_record into FILE (MCAP; with several laws
                       FILE_<law>.mcap); the run starts once the recorder is ready
  --record-compression NAME  none, zstd (default) or lz4
  --idle-poll on|off   wall mode: keep every CPU out of its idle halt during the run with one
                       SCHED_IDLE spinning thread per CPU, like the kernel's idle=poll (default:
                       on with --clock wall; see docs/qos.md)
  --stall-probe on|off wall mode: measure during the run how late this machine wakes a
                       SCHED_FIFO 99 thread on each CPU (every 0.5 ms), reported as host_late_*
                       in the JSON: the platform's share of any deadline miss (default: on)
  --help               this text
)";

const char* const kComponents[] = {"plant", "force_sensor", "joint_io", "trajectory_generator",
                                   "impedance_controller"};
// The loop's clock first, so that no cycle runs on the inputs of a process already gone (the
// controller would rightly hold the arm on a stale Wrench), and the hardware last.
const char* const kStopOrder[] = {"joint_io", "impedance_controller", "trajectory_generator",
                                  "force_sensor", "plant"};

struct Options {
  std::string config = IMP_DEFAULT_CONFIG, qos, profile, law = "all", clock = "lockstep", logs;
  std::map<std::string, std::string> vendors;
  std::string default_vendor = "fastdds";
  int domain = 0;
  bool json = false;
  std::string pause_name;  ///< --pause: process to freeze, when and for how long
  double pause_at_s = 0, pause_for_s = 0;
  std::string kill_name;  ///< --kill
  double kill_at_s = 0;
  std::string restart_name;  ///< --restart
  double restart_at_s = 0;
  double rearm_at_s = -1;                                   ///< --rearm; < 0: none
  std::vector<std::pair<double, std::string>> at_commands;  ///< --at, in the given order
  double timeout_s = 600;
  std::string interface_address, status_file;  ///< --interface, --status-file
  std::vector<std::string> peers;              ///< --peer
  bool multicast = false;
  std::vector<std::string> discovery_servers;       ///< --discovery-server
  tools::LaunchPlan plan;                           ///< --launch
  std::string record, record_compression = "zstd";  ///< --record, --record-compression
  bool idle_poll = true;                            ///< --idle-poll (wall mode only)
  bool stall_probe = true;                          ///< --stall-probe (wall mode only)
};

std::string Directory(const std::string& path) {
  const auto s = path.find_last_of('/');
  return s == std::string::npos ? "." : path.substr(0, s);
}

std::string SelfDirectory() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) throw Error("cannot locate imp_run's own directory");
  buf[n] = '\0';
  return Directory(buf);
}

Options Parse(int argc, char** argv, bool* help) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      *help = true;
      return o;
    }
    if (a == "--multicast") {
      o.multicast = true;
      continue;
    }
    if (a == "--json") {
      o.json = true;
      continue;
    }
    if (i + 1 >= argc) throw Error("option '" + a + "' needs a value (or is unknown)");
    const std::string v = argv[++i];
    if (a == "--config")
      o.config = v;
    else if (a == "--qos")
      o.qos = v;
    else if (a == "--profile")
      o.profile = v;
    else if (a == "--law")
      o.law = v;
    else if (a == "--clock")
      o.clock = v;
    else if (a == "--logs")
      o.logs = v;
    else if (a == "--vendor")
      o.default_vendor = v;
    else if (a == "--domain")
      o.domain = static_cast<int>(runtime::ParseIntOption("--domain", v, 0, 230));
    else if (a == "--interface")
      o.interface_address = v;
    else if (a == "--peer")
      o.peers.push_back(v);
    else if (a == "--discovery-server")
      o.discovery_servers.push_back(v);
    else if (a == "--status-file")
      o.status_file = v;
    else if (a == "--record")
      o.record = v;
    else if (a == "--record-compression")
      o.record_compression = v;
    else if (a == "--idle-poll")
      o.idle_poll = runtime::ParseOnOffOption("--idle-poll", v);
    else if (a == "--stall-probe")
      o.stall_probe = runtime::ParseOnOffOption("--stall-probe", v);
    else if (a == "--launch") {
      o.plan = tools::LoadLaunchPlan(v);
      for (const auto& [name, pattern] : o.plan) {
        bool known = false;
        for (const char* c : kComponents) known = known || name == c;
        if (!known) throw Error(v + ": unknown process '" + name + "'");
      }
    } else if (a == "--timeout")
      o.timeout_s = runtime::ParseDoubleOption("--timeout", v, 0.0, 1e6);
    else if (a == "--restart") {
      const size_t at = v.find('@');
      if (at == std::string::npos) throw Error("--restart: expected NAME@T, got '" + v + "'");
      o.restart_name = v.substr(0, at);
      o.restart_at_s = runtime::ParseDoubleOption("--restart", v.substr(at + 1), 0.0, 1e6);
    } else if (a == "--rearm") {
      o.rearm_at_s = runtime::ParseDoubleOption("--rearm", v, 0.0, 1e6);
    } else if (a == "--at") {
      const size_t colon = v.find(':');
      if (colon == std::string::npos || colon + 1 == v.size())
        throw Error("--at: expected T:COMMAND, got '" + v + "'");
      o.at_commands.emplace_back(runtime::ParseDoubleOption("--at", v.substr(0, colon), 0.0, 1e6),
                                 v.substr(colon + 1));
    } else if (a == "--kill") {
      const size_t at = v.find('@');
      if (at == std::string::npos) throw Error("--kill: expected NAME@T, got '" + v + "'");
      o.kill_name = v.substr(0, at);
      o.kill_at_s = runtime::ParseDoubleOption("--kill", v.substr(at + 1), 0.0, 1e6);
      bool known = false;
      for (const char* c : kComponents) known = known || o.kill_name == c;
      if (!known) throw Error("--kill: unknown process '" + o.kill_name + "'");
    } else if (a == "--pause") {
      const size_t at = v.find('@'), colon = v.find(':');
      if (at == std::string::npos || colon == std::string::npos || colon < at) {
        throw Error("--pause: expected NAME@T:D, got '" + v + "'");
      }
      o.pause_name = v.substr(0, at);
      o.pause_at_s =
          runtime::ParseDoubleOption("--pause", v.substr(at + 1, colon - at - 1), 0.0, 1e6);
      o.pause_for_s = runtime::ParseDoubleOption("--pause", v.substr(colon + 1), 0.0, 1e6);
      bool known = false;
      for (const char* c : kComponents) known = known || o.pause_name == c;
      if (!known) throw Error("--pause: unknown process '" + o.pause_name + "'");
    } else if (a == "--vendors") {
      size_t start = 0;
      while (start < v.size()) {
        const size_t comma = v.find(',', start);
        const std::string item = v.substr(start, comma - start);
        const size_t eq = item.find('=');
        if (eq == std::string::npos)
          throw Error("--vendors: expected NAME=VENDOR, got '" + item + "'");
        const std::string name = item.substr(0, eq);
        bool known = false;
        for (const char* c : kComponents) known = known || name == c;
        if (!known) throw Error("--vendors: unknown process '" + name + "'");
        o.vendors[name] = item.substr(eq + 1);
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    } else {
      throw Error("unknown option '" + a + "'");
    }
  }
  if (o.qos.empty()) o.qos = Directory(o.config) + "/qos.yaml";
  if (!o.restart_name.empty() && o.restart_name != o.kill_name)
    throw Error("--restart " + o.restart_name + ": only the process of --kill can be restarted");
  if (!o.restart_name.empty() && o.restart_at_s <= o.kill_at_s)
    throw Error("--restart: must come after the --kill time");
  return o;
}

/// What the scorer receives during one run.
struct Observations {
  std::mutex mutex;
  std::vector<msg::ControllerState> states;
  std::map<std::string, msg::Diagnostics> diagnostics;
  std::map<std::string, std::string> first_safe_stop;  ///< first "safe stop at t=…" reason
};

struct RunResult {
  RunSummary summary;
  std::uint64_t received = 0, expected = 0;
  std::map<std::string, msg::Diagnostics> diagnostics;
  double steps_per_s = 0;
  std::string usage_json;     ///< ,"<process>_cpu_s":…,"<process>_peak_rss_mib":…
  std::string platform_json;  ///< ,"host_late_…": the stall probe's figures (wall mode)
};

// Runs one law; throws imp::Error with the reason (and the failing process's log) on failure.
RunResult RunLaw(const Options& o, const SystemConfig& config, Law law, runtime::StopSignal& stop) {
  const contract::ClockMode clock = contract::ParseClockMode(o.clock);
  const contract::QosProfile qos = contract::LoadQosProfile(o.qos, clock, config.h_s);
  const auto steps = static_cast<std::uint64_t>(std::llround(config.duration_s / config.h_s));

  tp::ParticipantConfig pc;
  pc.vendor = tp::ParseVendor(o.default_vendor);
  pc.domain_id = o.domain;
  pc.name = "imp_run";
  if (!o.interface_address.empty()) {
    pc.loopback_only = false;
    pc.interface_address = o.interface_address;
    pc.allow_multicast = o.multicast;
  }
  pc.unicast_peers = o.peers;
  if (!pc.unicast_peers.empty()) pc.loopback_only = false;
  pc.discovery_servers = o.discovery_servers;
  auto participant = tp::CreateParticipant(pc);
  Observations seen;
  seen.states.reserve(steps);
  auto states = participant->CreateReader<msg::ControllerState>(
      contract::kControllerState, qos.state, [&](const msg::ControllerState& s) {
        std::lock_guard<std::mutex> lock(seen.mutex);
        if (seen.states.size() < steps) seen.states.push_back(s);
      });
  auto diagnostics = participant->CreateReader<msg::Diagnostics>(
      contract::kDiagnostics, qos.diagnostics, [&](const msg::Diagnostics& d) {
        if (!wire::ValidDiagnostics(d)) return;  // malformed (a rogue writer): never used
        std::lock_guard<std::mutex> lock(seen.mutex);
        seen.diagnostics[d.component] = d;
        if (d.reason.rfind("safe stop at t=", 0) == 0)
          seen.first_safe_stop.emplace(d.component, d.reason);  // kept only the first time
      });
  auto commands = participant->CreateWriter<msg::ModeCommand>(contract::kModeCommand, qos.command);
  std::vector<msg::PlantTruth> truth;  // ground truth, for judging faults
  truth.reserve(steps * 2);
  auto truth_reader = participant->CreateReader<msg::PlantTruth>(
      contract::kPlantTruth, qos.state, [&](const msg::PlantTruth& t) {
        std::lock_guard<std::mutex> lock(seen.mutex);
        if (truth.size() < truth.capacity()) truth.push_back(t);
      });
  double fault_plant_t = -1;       // plant time (JointState t_s) of the fault
  std::uint64_t fault_log_ns = 0;  // CLOCK_REALTIME of the fault (the recorder's log time)
  double fault_window_s = 0;       // its uncertainty (the --at command's duration)
  // Plant time now (caller holds seen.mutex): in wall mode the newest ControllerState's t_s
  // advanced by the CLOCK_MONOTONIC time since its stamp, so this process's own delivery lag
  // does not shift the fault's instant; in lockstep the newest t_s.
  const bool wall = contract::ParseClockMode(o.clock) == contract::ClockMode::kWall;
  const auto plant_now = [&] {
    if (seen.states.empty()) return 0.0;
    const msg::ControllerState& last = seen.states.back();
    if (!wall) return last.t_s;
    return last.t_s + 1e-9 * static_cast<double>(static_cast<std::int64_t>(runtime::MonotonicNs() -
                                                                           last.header.stamp_ns));
  };

  const std::string bin = SelfDirectory();
  std::string logs = o.logs.empty() ? "/tmp" : o.logs;
  std::unique_ptr<tools::RecorderChild> recorder;  // --record: started once all are ready
  std::string record_file;
  std::vector<std::unique_ptr<tools::ChildProcess>> children;
  std::map<std::string, std::vector<std::string>> argvs;  // for --restart
  bool killed = false;                                    // --kill has been carried out
  bool restarted = false;                                 // --restart has been carried out
  const auto gone = [&](const std::string& name) {        // killed and not (yet) restarted
    return killed && !restarted && name == o.kill_name;
  };
  for (const char* name : kComponents) {
    const auto v = o.vendors.find(name);
    std::vector<std::string> argv = {bin + "/imp_" + name,
                                     "--config",
                                     o.config,
                                     "--qos",
                                     o.qos,
                                     "--clock",
                                     o.clock,
                                     "--vendor",
                                     v == o.vendors.end() ? o.default_vendor : v->second,
                                     "--domain",
                                     std::to_string(o.domain),
                                     "--law",
                                     LawName(law)};
    if (!o.profile.empty()) argv.insert(argv.end(), {"--profile", o.profile});
    const auto launch = o.plan.find(name);
    if (launch != o.plan.end()) argv = tools::ExpandLaunch(launch->second, argv);
    children.push_back(std::make_unique<tools::ChildProcess>(
        name, argv, logs + "/" + LawName(law) + "_" + name + ".log"));
    argvs[name] = argv;
  }
  auto check_children = [&] {
    if (recorder) recorder->Check();
    for (auto& c : children) {
      if (gone(c->name())) continue;  // ended by the fault injection
      if (auto how = c->Poll()) {
        throw Error(c->name() + " ended early (" + *how + "); last lines of " + c->log_path() +
                    ":\n" + c->LogTail(8));
      }
    }
  };
  tools::StatusFile status(o.status_file);
  std::string phase = "starting";
  auto report = [&](bool force) {
    std::lock_guard<std::mutex> lock(seen.mutex);
    status.Update(phase, LawName(law), children, seen.diagnostics, force);
  };
  auto wait_until = [&](const std::function<bool()>& done, double seconds, const char* what) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!done()) {
      report(false);
      check_children();
      if (stop.requested()) throw Error("interrupted");
      if (std::chrono::steady_clock::now() > until) throw Error(std::string("timed out ") + what);
      stop.WaitFor(20ms);  // children report through DDS and waitpid; re-check at 50 Hz
    }
  };

  // Start-up: every process has matched its peers (Diagnostics mode >= ready).
  wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(seen.mutex);
        for (const char* name : kComponents) {
          const auto d = seen.diagnostics.find(name);
          if (d == seen.diagnostics.end() ||
              d->second.mode < static_cast<std::uint8_t>(contract::Mode::kReady)) {
            return false;
          }
        }
        return states.MatchedWriters() >= 1;
      },
      60, "waiting for every process to match its peers");
  // The recorder joins once the processes are ready, not before: its readers would otherwise
  // count as the peers a process waits for (the plant's "F/T reader" matched by the recorder
  // while the force sensor's is still being discovered, seen over a lossy link), and the run
  // starts only when it has matched every writer, so nothing of the run is missed.
  if (!o.record.empty()) {
    std::string& file = record_file;
    file = o.record;
    if (o.law == "all") {
      const size_t dot = file.find_last_of('.');
      const size_t cut =
          dot == std::string::npos || dot < file.find_last_of('/') + 1 ? file.size() : dot;
      file = file.substr(0, cut) + "_" + LawName(law) + file.substr(cut);
    }
    std::vector<std::string> common = {
        "--config", o.config,   "--qos",          o.qos,      "--clock",
        o.clock,    "--vendor", o.default_vendor, "--domain", std::to_string(o.domain)};
    if (!o.interface_address.empty())
      common.insert(common.end(), {"--interface", o.interface_address});
    for (const std::string& peer : o.peers) common.insert(common.end(), {"--peer", peer});
    for (const std::string& server : o.discovery_servers) {
      common.insert(common.end(), {"--discovery-server", server});
    }
    // With a discovery server, the processes of another vendor publish through imp_bridge.
    int bridged = 0;
    for (const auto& [name, vendor] : o.vendors) {
      bridged += !o.discovery_servers.empty() && vendor != o.default_vendor ? 1 : 0;
    }
    if (bridged > 0) common.insert(common.end(), {"--bridged", std::to_string(bridged)});
    recorder = std::make_unique<tools::RecorderChild>(bin + "/imp_record", common, file,
                                                      o.record_compression,
                                                      logs + "/" + LawName(law) + "_recorder.log");
  }
  if (recorder) {
    wait_until([&] { return recorder->Ready(); }, 60, "waiting for the recorder to match");
  }
  // Covers the run from its command to its end: a deadline missed while the machine itself
  // paused shows here as a late wake-up of a real-time thread.
  std::unique_ptr<runtime::StallProbe> stall_probe;
  if (o.stall_probe && clock == contract::ClockMode::kWall) {
    stall_probe = std::make_unique<runtime::StallProbe>(std::chrono::microseconds(500), 99);
  }
  msg::ModeCommand run;
  run.header = wire::MakeHeader(0, 0, "imp_run");
  run.target = "*";
  run.command = static_cast<std::uint8_t>(contract::Command::kRun);
  commands.Write(run);
  phase = "running";
  report(true);
  const auto started = std::chrono::steady_clock::now();
  int pause_stage = o.pause_name.empty() ? 2 : 0;  // 0: before SIGSTOP, 1: stopped, 2: done
  size_t at_done = 0;                              // --at commands carried out
  double rearm_plant_t = -1;                       // plant time when the re-arm was sent
  int joint_io_mode_before_rearm = -1, controller_mode_before_rearm = -1;
  auto pause_child = [&](int signal) {
    for (auto& c : children) {
      if (c->name() == o.pause_name) c->Signal(signal);
    }
  };

  wait_until(
      [&] {
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        if (pause_stage == 0 && t >= o.pause_at_s) {
          pause_child(SIGSTOP);
          pause_stage = 1;
        } else if (pause_stage == 1 && t >= o.pause_at_s + o.pause_for_s) {
          pause_child(SIGCONT);
          pause_stage = 2;
        }
        if (at_done < o.at_commands.size() && t >= o.at_commands[at_done].first) {
          const std::string& command = o.at_commands[at_done].second;
          // The fault's instant: somewhere while the command runs (starting one takes tens of
          // ms on a loaded machine): fault_at_s is its start, fault_window_s its duration.
          double before = 0;
          const std::uint64_t before_log_ns = runtime::RealtimeNs();
          {
            std::lock_guard<std::mutex> lock(seen.mutex);
            before = plant_now();
          }
          const int rc = std::system(command.c_str());
          {
            std::lock_guard<std::mutex> lock(seen.mutex);
            if (fault_plant_t < 0) {
              fault_plant_t = before;
              fault_log_ns = before_log_ns;
              fault_window_s = plant_now() - before;
            }
          }
          std::fprintf(stderr, "imp_run: at %.2f s: '%s' (status %d)\n", t, command.c_str(), rc);
          if (rc != 0) throw Error("--at command failed: " + command);
          ++at_done;
        }
        if (killed && !restarted && !o.restart_name.empty() && t >= o.restart_at_s) {
          for (auto& c : children) {
            if (c->name() != o.restart_name) continue;
            {
              std::lock_guard<std::mutex> lock(seen.mutex);
              seen.diagnostics.erase(o.restart_name);  // ready again only when it says so
            }
            c = std::make_unique<tools::ChildProcess>(
                o.restart_name, argvs[o.restart_name],
                logs + "/" + LawName(law) + "_" + o.restart_name + "_restarted.log");
            std::fprintf(stderr, "imp_run: restarted %s at %.2f s\n", o.restart_name.c_str(), t);
          }
          restarted = true;
        }
        std::lock_guard<std::mutex> lock(seen.mutex);
        // The fault's instant in plant time (see plant_now).
        const double last_answer = plant_now();
        if (pause_stage == 1 && fault_plant_t < 0) {
          fault_plant_t = last_answer;
          fault_log_ns = runtime::RealtimeNs();
        }
        if (o.rearm_at_s >= 0 && rearm_plant_t < 0 && t >= o.rearm_at_s) {
          const auto r = seen.diagnostics.find(o.restart_name);
          const bool ready = o.restart_name.empty() ||
                             (restarted && r != seen.diagnostics.end() &&
                              r->second.mode >= static_cast<std::uint8_t>(contract::Mode::kReady));
          if (ready) {
            const auto j = seen.diagnostics.find("joint_io");
            joint_io_mode_before_rearm = j == seen.diagnostics.end() ? -1 : j->second.mode;
            const auto c = seen.diagnostics.find("impedance_controller");
            controller_mode_before_rearm = c == seen.diagnostics.end() ? -1 : c->second.mode;
            msg::ModeCommand rearm = run;
            rearm.header.seq = 2;  // a new run command: re-arm
            commands.Write(rearm);
            rearm_plant_t = last_answer;
            std::fprintf(stderr, "imp_run: re-arm sent at %.2f s (t = %.4f s)\n", t, last_answer);
          }
        }
        if (!o.kill_name.empty()) {
          if (!killed && t >= o.kill_at_s) {
            for (auto& c : children) {
              if (c->name() == o.kill_name) c->Signal(SIGKILL);
            }
            killed = true;
            fault_plant_t = last_answer;
            fault_log_ns = runtime::RealtimeNs();
          }
          return killed && t >= config.duration_s;  // judged on wall time, not on states
        }
        return pause_stage == 2 && at_done == o.at_commands.size() && seen.states.size() >= steps;
      },
      o.timeout_s + config.duration_s, "waiting for the task to finish");

  const double run_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::string platform_json;
  if (stall_probe) {
    const runtime::StallSummary p = stall_probe->Stop();
    char item[256];
    std::snprintf(item, sizeof(item),
                  ",\"host_late_over_1ms\":%llu,\"host_late_over_5ms\":%llu,"
                  "\"host_late_max_us\":%.1f,\"host_probe_realtime\":%s",
                  static_cast<unsigned long long>(p.late_over_1ms),
                  static_cast<unsigned long long>(p.late_over_5ms), p.late_max_us,
                  p.realtime_cpus == p.cpus && p.cpus > 0 ? "true" : "false");
    platform_json = item;
    std::fprintf(stderr,
                 "imp_run: platform: %llu of %llu wake-ups of a SCHED_FIFO thread on %d CPUs "
                 "late by > 1 ms, the latest by %.2f ms%s\n",
                 static_cast<unsigned long long>(p.late_over_1ms),
                 static_cast<unsigned long long>(p.wakeups), p.cpus, p.late_max_us / 1e3,
                 p.realtime_cpus == p.cpus ? "" : " (probe not real-time: no permission)");
  }
  std::string usage_json;
  for (auto& c : children) {
    const tools::ChildProcess::Usage u = c->ResourceUsage();
    char item[256];
    std::snprintf(item, sizeof(item), ",\"%s_cpu_s\":%.3f,\"%s_peak_rss_mib\":%.1f",
                  c->name().c_str(), u.cpu_s, c->name().c_str(), u.peak_rss_mib);
    usage_json += item;
    std::fprintf(stderr, "imp_run: %-21s cpu %6.2f s, peak RSS %6.1f MiB\n", c->name().c_str(),
                 u.cpu_s, u.peak_rss_mib);
  }
  std::fprintf(stderr, "imp_run: %s %s: %llu steps in %.2f s (%.0f steps/s)\n", LawName(law),
               o.clock.c_str(), static_cast<unsigned long long>(steps), run_s,
               static_cast<double>(steps) / run_s);

  // Judge the fault by ground truth before the stop command changes any mode.
  std::string fault_json;
  {
    std::lock_guard<std::mutex> lock(seen.mutex);
    {
      // The safe reaction's instant, from "safe stop at t=…" of joint_io or the controller
      // (whichever held first), relative to the fault.
      const auto mode_of = [&](const char* name, std::string* reason, double* safe_t) {
        const auto d = seen.diagnostics.find(name);
        *reason = d == seen.diagnostics.end() ? "" : d->second.reason;
        const auto first = seen.first_safe_stop.find(name);
        *safe_t = first == seen.first_safe_stop.end()
                      ? NAN
                      : wire::SafeStopTime(first->second).value_or(NAN);
        return d == seen.diagnostics.end() ? -1 : static_cast<int>(d->second.mode);
      };
      std::string reason, controller_reason;
      double joint_io_safe_t = NAN, controller_safe_t = NAN;
      const int mode = mode_of("joint_io", &reason, &joint_io_safe_t);
      const int controller_mode =
          mode_of("impedance_controller", &controller_reason, &controller_safe_t);
      const bool by_controller =
          !std::isnan(controller_safe_t) &&
          (std::isnan(joint_io_safe_t) || controller_safe_t < joint_io_safe_t);
      const double safe_t = by_controller ? controller_safe_t : joint_io_safe_t;
      // Drop: from the fault (or, without one, the first safe stop) until the re-arm (after
      // it the arm follows its task again); |τ| over the whole run.
      const double from = fault_plant_t >= 0 ? fault_plant_t : safe_t;
      const double until = rearm_plant_t >= 0 ? rearm_plant_t : INFINITY;
      double y_fault = NAN, drop = 0, tau_max[2] = {0, 0};
      for (const msg::PlantTruth& p : truth) {
        tau_max[0] = std::max(tau_max[0], std::abs(p.tau_Nm[0]));
        tau_max[1] = std::max(tau_max[1], std::abs(p.tau_Nm[1]));
        if (!(p.t_s >= from) || p.t_s > until) continue;
        if (std::isnan(y_fault)) y_fault = p.x_m[1];
        drop = std::max(drop, y_fault - p.x_m[1]);
      }
      const double safe_after_s = std::isnan(safe_t) ? -1 : safe_t - fault_plant_t;
      const std::string tag = "re-armed at t=";
      // strtod: a malformed reason (any Diagnostics may arrive) yields 0, never an exception.
      const double rearmed_t =
          reason.rfind(tag, 0) == 0 ? std::strtod(reason.c_str() + tag.size(), nullptr) : -1;
      // Tracking after the re-arm, once settled (1.5 s): largest ‖ξ‖ of the ControllerStates.
      double xi_max_after = -1;
      if (rearm_plant_t >= 0) {
        for (const msg::ControllerState& c : seen.states) {
          if (c.t_s >= rearm_plant_t + 1.5)
            xi_max_after = std::max(xi_max_after, std::hypot(c.xi_m[0], c.xi_m[1]));
        }
      }
      char buf[1200];
      std::snprintf(buf, sizeof(buf),
                    ",\"joint_io_mode\":%d,\"joint_io_reason\":\"%s\",\"controller_mode\":%d,"
                    "\"controller_reason\":\"%s\",\"safe_by\":\"%s\",\"safe_drop_m\":%.6f,"
                    "\"truth_tau_max_Nm\":[%.3f,%.3f]",
                    mode, reason.c_str(), controller_mode, controller_reason.c_str(),
                    std::isnan(safe_t) ? "" : (by_controller ? "impedance_controller" : "joint_io"),
                    drop, tau_max[0], tau_max[1]);
      fault_json = buf;
      if (fault_plant_t >= 0) {
        std::snprintf(
            buf, sizeof(buf),
            ",\"fault_at_s\":%.4f,\"fault_window_s\":%.4f,\"fault_drop_m\":%.6f,\"fault_tau_max_"
            "Nm\":[%.3f,%.3f],"
            "\"fault_safe_after_s\":%.4f,\"rearm_at_s\":%.4f,\"joint_io_mode_before_rearm\":%d,"
            "\"controller_mode_before_rearm\":%d,\"joint_io_rearmed_at_s\":%.4f,"
            "\"xi_max_after_rearm_m\":%.6f",
            fault_plant_t, fault_window_s, drop, tau_max[0], tau_max[1], safe_after_s,
            rearm_plant_t, joint_io_mode_before_rearm, controller_mode_before_rearm, rearmed_t,
            xi_max_after);
        fault_json += buf;
      }
    }
  }

  // End of task: every process freezes its counters and reports them, then all are stopped;
  // every process must exit 0 on SIGTERM.
  msg::ModeCommand finish = run;
  finish.header.seq = 1;
  finish.command = static_cast<std::uint8_t>(contract::Command::kStop);
  phase = "stopping";
  report(true);
  commands.Write(finish);
  wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(seen.mutex);
        for (const char* name : kComponents) {
          if (gone(name)) continue;
          const auto d = seen.diagnostics.find(name);
          if (d == seen.diagnostics.end() || d->second.reason != "task finished") return false;
        }
        return true;
      },
      30, "waiting for the final diagnostics");
  std::string failures;
  for (const char* name : kStopOrder) {
    const auto it = std::find_if(children.begin(), children.end(),
                                 [&](const auto& c) { return c->name() == name; });
    if (it == children.end() || gone(name)) continue;
    auto& c = *it;
    // DDS teardown can wait for a departed peer's lease (about 10 s): allow 30 s, and say so
    // when it took long.
    const auto asked = std::chrono::steady_clock::now();
    const auto status = c->Stop(SIGTERM, 30s);
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
    if (took > 2.0)
      std::fprintf(stderr, "imp_run: %s took %.1f s to stop\n", c->name().c_str(), took);
    if (!status) {
      c->Stop(SIGKILL, 5s);
      failures += c->name() + " did not stop within 30 s of SIGTERM\n";
    } else if (*status != 0) {
      failures +=
          c->name() + " exited with status " + std::to_string(*status) + ":\n" + c->LogTail(8);
    }
  }
  if (recorder) failures += recorder->Stop();  // after the processes: the whole run is recorded
  if (recorder && fault_log_ns > 0 && failures.empty()) {
    // The recording up to the fault: no sample of a counted stream missing before it, and every
    // ControllerState this scorer received from before the fault also in the file.
    std::uint64_t missing = 0, streams = 0;
    for (const record::StreamGaps& g : record::RecordingGapsBefore(record_file, fault_log_ns)) {
      ++streams;
      missing += g.missing;
      if (g.missing > 0) {
        std::fprintf(stderr,
                     "imp_run: recording gap before the fault: %s from %s: %llu of seq %llu..%llu "
                     "missing\n",
                     g.topic.c_str(), g.source.c_str(), static_cast<unsigned long long>(g.missing),
                     static_cast<unsigned long long>(g.first_seq),
                     static_cast<unsigned long long>(g.last_seq));
      }
    }
    std::vector<std::uint64_t> state_seqs;
    {
      std::lock_guard<std::mutex> lock(seen.mutex);
      for (const msg::ControllerState& st : seen.states) {
        if (st.t_s < fault_plant_t && st.header.source == "impedance_controller")
          state_seqs.push_back(st.header.seq);
      }
    }
    const std::uint64_t states_missing = record::MissingFromRecording(
        record_file, contract::kControllerState, "impedance_controller", state_seqs);
    if (states_missing > 0) {
      std::fprintf(stderr,
                   "imp_run: recording gap before the fault: %llu of the %zu ControllerStates "
                   "received before it are not in the recording\n",
                   static_cast<unsigned long long>(states_missing), state_seqs.size());
    }
    char gaps[192];
    std::snprintf(gaps, sizeof(gaps),
                  ",\"recording_streams_before_fault\":%llu,\"recording_states_before_fault\":%zu,"
                  "\"recording_gaps_before_fault\":%llu",
                  static_cast<unsigned long long>(streams), state_seqs.size(),
                  static_cast<unsigned long long>(missing + states_missing));
    fault_json += gaps;
  }
  phase = failures.empty() ? "done" : "failed";
  report(true);
  if (!failures.empty()) throw Error(failures);

  // Score exactly as the in-process reproduction does (joint_io's saturation on τ).
  RunResult result;
  std::lock_guard<std::mutex> lock(seen.mutex);
  result.summary = {law, config.profile.name,
                    tools::ScoreControllerStates(config, seen.states, false).metrics};
  result.received = seen.states.size();
  result.expected = steps;
  result.diagnostics = seen.diagnostics;
  result.steps_per_s = static_cast<double>(steps) / run_s;
  result.usage_json = usage_json + fault_json;
  result.platform_json = platform_json;
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  runtime::StopSignal stop;
  Options o;
  std::vector<Law> laws;
  SystemConfig config;
  try {
    bool help = false;
    o = Parse(argc, argv, &help);
    if (help) {
      std::printf("%s", kUsage);
      return 0;
    }
    try {
      laws = o.law == "all" ? std::vector<Law>{Law::kPd, Law::kTanhD, Law::kHogan}
                            : std::vector<Law>{ParseLaw(o.law)};
    } catch (const Error& e) {
      throw Error(std::string("--law: ") + e.what());
    }
    // Every law that will run is checked against the gains (eq. 33), as each process will.
    for (Law law : laws) config = LoadSystemConfig(o.config, o.profile, LawName(law));
    contract::ClockMode clock = contract::ClockMode::kLockstep;
    try {
      clock = contract::ParseClockMode(o.clock);
    } catch (const Error& e) {
      throw Error(std::string("--clock: ") + e.what());
    }
    contract::LoadQosProfile(o.qos, clock, config.h_s);
    const auto vendor = [](const std::string& option, const std::string& name) {
      try {
        tp::ParseVendor(name);
      } catch (const tp::TransportError&) {
        throw Error(option + ": unknown vendor '" + name + "' (expected fastdds or cyclone)");
      }
    };
    vendor("--vendor", o.default_vendor);
    for (const auto& [name, v] : o.vendors) vendor("--vendors " + name, v);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imp_run: %s\n", e.what());
    return 2;
  }
  std::vector<RunSummary> runs;
  std::vector<std::string> json;
  std::unique_ptr<runtime::CpuIdlePoller> idle_poll;
  if (o.idle_poll && contract::ParseClockMode(o.clock) == contract::ClockMode::kWall) {
    idle_poll = std::make_unique<runtime::CpuIdlePoller>();
    std::fprintf(stderr, "imp_run: idle poll on %d CPUs (--idle-poll off to disable)\n",
                 idle_poll->cpus());
  }
  const int idle_poll_cpus = idle_poll ? idle_poll->cpus() : 0;
  try {
    for (Law law : laws) {
      const RunResult r = RunLaw(o, config, law, stop);
      runs.push_back(r.summary);
      std::string line = ToJson(r.summary);
      const auto jio = r.diagnostics.find("joint_io");
      const auto ctl = r.diagnostics.find("impedance_controller");
      char extra[1024];
      std::uint64_t misses = 0;
      for (const auto& [name, d] : r.diagnostics) misses += d.deadline_missed;
      std::snprintf(
          extra, sizeof(extra),
          ",\"clock\":\"%s\",\"received\":%llu,\"expected\":%llu,\"deadline_missed\":%llu,"
          "\"latency_p50_us\":%.3f,\"latency_p99_us\":%.3f,\"latency_max_us\":%.3f,"
          "\"wrench_latency_p50_us\":%.3f,\"wrench_latency_p99_us\":%.3f}",
          o.clock.c_str(), static_cast<unsigned long long>(r.received),
          static_cast<unsigned long long>(r.expected), static_cast<unsigned long long>(misses),
          jio == r.diagnostics.end() ? 0.0 : jio->second.latency_p50_us,
          jio == r.diagnostics.end() ? 0.0 : jio->second.latency_p99_us,
          jio == r.diagnostics.end() ? 0.0 : jio->second.latency_max_us,
          ctl == r.diagnostics.end() ? 0.0 : ctl->second.latency_p50_us,
          ctl == r.diagnostics.end() ? 0.0 : ctl->second.latency_p99_us);
      line.pop_back();
      std::string per_process;
      for (const auto& [name, d] : r.diagnostics) {
        per_process += ",\"" + name + "_deadline_missed\":" + std::to_string(d.deadline_missed);
      }
      char rate[64];
      std::snprintf(rate, sizeof(rate), ",\"steps_per_s\":%.1f,\"idle_poll_cpus\":%d",
                    r.steps_per_s, idle_poll_cpus);
      std::string tail = extra;
      tail.insert(tail.size() - 1, per_process + rate + r.platform_json + r.usage_json);
      json.push_back(line + tail);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imp_run: %s\n", e.what());
    return 1;
  }
  PrintTable(stdout, runs);
  if (o.json) {
    for (const std::string& j : json) std::printf("%s\n", j.c_str());
  }
  return 0;
}
