#include "run/run_options.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <type_traits>

#include "imp/contract/qos_profile.h"
#include "imp/error.h"
#include "imp/mcap/mcap.h"
#include "imp/potential_registry.h"
#include "imp/transport/security.h"
#include "imp/transport/transport.h"
#include "runtime/cli.h"

namespace imp::tools {
namespace {

bool IsComponent(const std::string& name) {
  const auto& all = SystemComponents();
  return std::find(all.begin(), all.end(), name) != all.end();
}

std::string Directory(const std::string& path) {
  const auto s = path.find_last_of('/');
  return s == std::string::npos ? "." : s == 0 ? "/" : path.substr(0, s);
}

/// Declares option `name` (value shown as `type` in --help; "": CLI11's TEXT, as the process
/// binaries show the options they share with imp_run) whose value `parse` reads; parse's imp::Error
/// becomes the CLI11 error that imp::cli::Parse reports as a usage error ("--name: what").
void AddParsed(CLI::App& app, const std::string& name, const std::string& type,
               const std::string& help, std::function<void(const std::string&)> parse) {
  const auto checked = [name, parse](const std::string& value) {
    try {
      parse(value);
    } catch (const std::exception& e) {
      const std::string what = e.what();
      throw CLI::ValidationError(what.rfind(name + ":", 0) == 0 ? what : name + ": " + what);
    }
  };
  CLI::Option* option = app.add_option_function<std::string>(name, checked, help);
  if (!type.empty()) option->type_name(type);
}

/// Declares option `name` (`type` as for AddParsed) that keeps its text in `*value` (repeatable
/// when `value` is a list).
template <class T>
void AddText(CLI::App& app, const std::string& name, const std::string& type, T* value,
             const std::string& help) {
  CLI::Option* option = app.add_option(name, *value, help);
  if (!type.empty()) option->type_name(type);
  if constexpr (std::is_same_v<T, std::vector<std::string>>)
    option->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void CheckVendor(const std::string& name) {
  try {
    transport::ParseVendor(name);
  } catch (const std::exception&) {
    throw Error("unknown vendor '" + name + "' (expected fastdds or cyclone)");
  }
}

/// --vendors NAME=VENDOR,...
std::map<std::string, std::string> ParseVendors(const std::string& v) {
  std::map<std::string, std::string> vendors;
  size_t start = 0;
  while (start < v.size()) {
    const size_t comma = v.find(',', start);
    const std::string item = v.substr(start, comma - start);
    const size_t eq = item.find('=');
    if (eq == std::string::npos) throw Error("expected NAME=VENDOR, got '" + item + "'");
    const std::string name = item.substr(0, eq);
    if (!IsComponent(name) && name != "recorder" && name != "live")
      throw Error("unknown process '" + name + "' (a process of the system, recorder or live)");
    try {
      CheckVendor(item.substr(eq + 1));
    } catch (const Error& e) {
      throw Error(name + ": " + e.what());
    }
    vendors[name] = item.substr(eq + 1);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return vendors;
}

// `text` split on spaces (an emulator's options).
std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  for (const char c : text + " ") {
    if (c != ' ') {
      word += c;
    } else if (!word.empty()) {
      words.push_back(word);
      word.clear();
    }
  }
  return words;
}

}  // namespace

const std::vector<std::string>& SystemComponents() {
  static const std::vector<std::string> names = {"plant", "force_sensor", "joint_io",
                                                 "trajectory_generator", "impedance_controller"};
  return names;
}

std::string SecurityFolder(const RunOptions& o, const std::string& identity) {
  return o.security.empty() ? std::string() : o.security + "/" + identity;
}

const std::string& RunOptions::VendorOf(const std::string& name) const {
  const auto v = vendors.find(name);
  return v == vendors.end() ? default_vendor : v->second;
}

void AddRunOptions(CLI::App& app, RunOptions& o) {
  using runtime::ParseDoubleOption;
  using V = const std::string&;
  // As before CLI11: an option given twice takes its last value (imp_deploy appends overrides).
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  AddText(app, "--config", "", &o.config, "system configuration (default: " + o.config + ")");
  AddText(app, "--qos", "", &o.qos, "QoS file (default: qos.yaml beside the configuration)");
  AddText(app, "--profile", "", &o.profile,
          "plant profile (ideal, rig or a path; default: the configuration's)");
  AddParsed(
      app, "--law", "", LawNameList() + ", or all: the paper's three (default: all)", [&o](V v) {
        o.all_laws = v == "all";
        o.laws.clear();
        for (const std::string& name : o.all_laws ? PaperLawNames() : std::vector<std::string>{v}) {
          o.laws.push_back(ParseLaw(name));
        }
      });
  AddParsed(app, "--clock", "", "lockstep (default) or wall", [&o](V v) {
    contract::ParseClockMode(v);
    o.clock = v;
  });
  AddParsed(app, "--vendor", "", "fastdds (default) or cyclone for every process", [&o](V v) {
    CheckVendor(v);
    o.default_vendor = v;
  });
  AddParsed(app, "--vendors", "LIST",
            "per process, e.g. plant=cyclone,force_sensor=cyclone (also recorder=, live=)",
            [&o](V v) { o.vendors = ParseVendors(v); });
  AddParsed(app, "--domain", "", "DDS domain id (default: 0)", [&o](V v) {
    o.domain = static_cast<int>(runtime::ParseIntOption("--domain", v, 0, 230));
  });
  AddText(app, "--logs", "DIR", &o.logs,
          "one log per process and law (default: a fresh folder /tmp/imp_run.XXXXXX per run)");
  app.add_flag("--json", o.json, "also print one JSON object per run");
  AddParsed(app, "--timeout", "S", "give up on a run after S seconds (default: 600)",
            [&o](V v) { o.timeout_s = ParseDoubleOption("--timeout", v, 0.0, 1e6); });
  AddText(app, "--pause", "NAME@T:D", &o.faults.pause,
          "fault injection: freeze process NAME (SIGSTOP) T s after the run command, for D s, "
          "then continue it (SIGCONT)");
  AddText(app, "--kill", "NAME@T", &o.faults.kill,
          "fault injection: SIGKILL process NAME T s after the run command; the run then lasts "
          "timing.duration_s of wall time and is judged by the plant's ground truth (fault_* "
          "fields in the JSON)");
  AddText(app, "--restart", "NAME@T", &o.faults.restart,
          "after --kill: start process NAME again T s after the run command");
  AddParsed(app, "--rearm", "T",
            "send ModeCommand run again (an explicit re-arm) T s after the run command, or as "
            "soon after as a restarted process is ready",
            [&o](V v) { o.faults.rearm_at_s = ParseDoubleOption("--rearm", v, 0.0, 1e6); });
  AddText(app, "--at", "T:COMMAND", &o.faults.at,
          "fault injection: run /bin/sh -c COMMAND T s after the run command (repeatable; e.g. "
          "a link cut); the first one is the fault's instant");
  AddText(app, "--interface", "", &o.interface_address,
          "own DDS participant on this IPv4 interface only (spread systems)");
  AddText(app, "--peer", "", &o.peers, "own unicast discovery peer on another host (repeatable)");
  app.add_flag("--multicast", o.multicast, "with --interface: multicast discovery too");
  AddText(app, "--discovery-server", "", &o.discovery_servers,
          "own discovery through this server only (repeatable)");
  AddParsed(app, "--launch", "FILE",
            "how to start each process (wrappers, extra options; see launch_plan.h)", [&o](V v) {
              o.plan = LoadLaunchPlan(v);
              for (const auto& [name, pattern] : o.plan) {
                if (!IsComponent(name) && name != kNetFtEmulator && name != kUdpImageEmulator) {
                  throw Error(v + ": unknown process '" + name + "'");
                }
              }
            });
  AddText(app, "--security", "DIR", &o.security,
          "DDS Security: DIR holds one identity folder per process, operator and recorder "
          "(imp_deploy keys makes them; default: none)");
  AddText(app, "--status-file", "PATH", &o.status_file,
          "keep the state of the run (phase, each process's mode) in PATH");
  AddText(app, "--record", "FILE", &o.record,
          "record every topic with imp_record into FILE (MCAP; with several laws "
          "FILE_<law>.mcap); the run starts once the recorder is ready");
  app.add_flag("--live", o.live,
               "start imp_live beside the run (Foxglove WebSocket server and web page on "
               "--live-bind:--live-port; docs/live.md); its failure does not stop the run");
  AddText(app, "--observe", "NAME=PID", &o.observe,
          "watch process PID (not started by imp_run, e.g. imp_deploy's imp_bridge) as an "
          "observer NAME: its end is reported, the run goes on (repeatable)");
  AddParsed(app, "--live-bind", "ADDR", "imp_live's IPv4 address (default 127.0.0.1)", [&o](V v) {
    runtime::CheckIpv4Option("--live-bind", v);
    o.live_bind = v;
  });
  AddParsed(app, "--live-port", "N", "imp_live's TCP port (default 8765; 0: any free one)",
            [&o](V v) {
              o.live_port = static_cast<int>(runtime::ParseIntOption("--live-port", v, 0, 65535));
            });
  AddParsed(app, "--record-compression", "NAME", "none, zstd (default) or lz4", [&o](V v) {
    mcap::ParseCompression(v);
    o.record_compression = v;
  });
  AddParsed(app, "--device", "NAME",
            "force_sensor's F/T device: sim (the plant's sensor) or netft (the ATI Net F/T "
            "driver, with imp_netft_emulator started as the box; wall clock only); default: the "
            "configuration's",
            [&o](V v) {
              if (v != "sim" && v != "netft") {
                throw Error("unknown F/T device '" + v + "' (expected sim or netft)");
              }
              o.device = v;
            });
  AddParsed(app, "--emulator", "ARGS",
            "with --device netft: options of imp_netft_emulator, e.g. \"--drop 5 --stall "
            "200@3\" (its faults; see imp_netft_emulator --help)",
            [&o](V v) { o.emulator_args = Words(v); });
  AddParsed(app, "--joint-device", "NAME",
            "joint_io's device: plant (the simulated plant's) or udp_image (the UDP process "
            "image plug-in, with imp_udp_image_emulator started as the I/O box; wall clock "
            "only); default: the configuration's",
            [&o](V v) {
              if (v != "plant" && v != "udp_image") {
                throw Error("unknown joint device '" + v + "' (expected plant or udp_image)");
              }
              o.joint_device = v;
            });
  AddParsed(app, "--joint-emulator", "ARGS",
            "with --joint-device udp_image: options of imp_udp_image_emulator, e.g. "
            "\"--amp-fault 1.0\" (its faults; see imp_udp_image_emulator --help)",
            [&o](V v) { o.joint_emulator_args = Words(v); });
  AddParsed(app, "--idle-poll", "on|off",
            "wall mode: keep every CPU out of its idle halt during the run with one SCHED_IDLE "
            "spinning thread per CPU, like the kernel's idle=poll (default: on; docs/qos.md)",
            [&o](V v) { o.idle_poll = runtime::ParseOnOffOption("--idle-poll", v); });
  AddParsed(app, "--stall-probe", "on|off",
            "wall mode: measure during the run how late this machine wakes a SCHED_FIFO 99 "
            "thread on each CPU (every 0.5 ms), reported as host_late_* in the JSON: the "
            "platform's share of any deadline miss (default: on)",
            [&o](V v) { o.stall_probe = runtime::ParseOnOffOption("--stall-probe", v); });
  CLI::Option* study =
      app.add_option("--study", o.study,
                     "a Monte Carlo study of imp_design sweep (docs/design.md) run across "
                     "processes: --runs N draws of its uncertain: block (--seed S, the same "
                     "draws as imp_design sweep), each law of the study per draw, compared paired "
                     "and with the in-process run of the same draw")
          ->type_name("FILE");
  CLI::Option* runs = app.add_option("--runs", o.runs, "with --study: Monte Carlo runs (>= 1)")
                          ->type_name("N")
                          ->check(CLI::Range(1, 100000));
  CLI::Option* seed =
      app.add_option("--seed", o.seed, "with --study: seed of the draws (default: 1)")
          ->type_name("S");
  study->needs(runs);
  runs->needs(study);
  seed->needs(study);
  // The study names its configuration, profile and laws; faults and recordings are per run.
  for (const char* other : {"--config", "--profile", "--law", "--pause", "--kill", "--restart",
                            "--rearm", "--at", "--record"})
    study->excludes(app.get_option(other));
}

void CheckRunOptions(RunOptions& o) {
  if (o.qos.empty()) o.qos = Directory(o.config) + "/qos.yaml";
  if (o.netft() && !o.wall()) {
    throw Error("--device netft: the Net F/T streams in wall time; add --clock wall");
  }
  if (!o.emulator_args.empty() && !o.netft()) throw Error("--emulator: needs --device netft");
  if (o.udp_image() && !o.wall()) {
    throw Error("--joint-device udp_image: the I/O box cycles in wall time; add --clock wall");
  }
  if (!o.joint_emulator_args.empty() && !o.udp_image())
    throw Error("--joint-emulator: needs --joint-device udp_image");
  if (!o.interface_address.empty()) runtime::CheckIpv4Option("--interface", o.interface_address);
  for (const std::string& peer : o.peers) runtime::CheckIpv4Option("--peer", peer);
  for (const auto& [name, vendor] : o.vendors) {
    if (!o.security.empty() && vendor != o.default_vendor) {  // docs/security.md, mixed vendors
      throw Error("--security with --vendors " + name + "=" + vendor + " beside " +
                  o.default_vendor +
                  ": Fast DDS 2.9 and Cyclone DDS 0.10 cannot complete the secure handshake "
                  "(Cyclone cannot read Fast DDS's DH public key); use one vendor");
    }
  }
  if (!o.security.empty()) {  // imp_run's own identity, checked before any process starts
    try {
      transport::CheckSecurityFiles(transport::SecurityFilesIn(SecurityFolder(o, "operator")));
    } catch (const transport::TransportError& e) {
      throw Error(std::string("--security: ") + e.what());
    }
  }
  o.observed.clear();
  for (const std::string& spec : o.observe) {
    const std::size_t eq = spec.find('=');
    const std::string name = spec.substr(0, eq);
    if (eq == std::string::npos || name.empty() ||
        name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") != std::string::npos)
      throw Error("--observe " + spec + ": expected NAME=PID, NAME in lowercase letters and '_'");
    o.observed.emplace_back(
        name, static_cast<int>(runtime::ParseIntOption("--observe " + name, spec.substr(eq + 1), 1,
                                                       std::numeric_limits<int>::max())));
  }
  if (!o.logs.empty() && ::access(o.logs.c_str(), W_OK | X_OK) != 0)
    throw Error("--logs " + o.logs + ": not a writable folder");
  if (!o.record.empty() && ::access(Directory(o.record).c_str(), W_OK | X_OK) != 0) {
    throw Error("--record " + o.record + ": folder " + Directory(o.record) +
                " does not exist or is not writable");
  }
}

void CreateLogFolder(RunOptions& o) {
  if (o.logs.empty()) {
    char folder[] = "/tmp/imp_run.XXXXXX";
    if (::mkdtemp(folder) == nullptr)
      throw Error(std::string("cannot create a log folder under /tmp: ") + std::strerror(errno));
    o.logs = folder;
    std::fprintf(stderr, "imp_run: logs in %s\n", folder);
  }
}

}  // namespace imp::tools
