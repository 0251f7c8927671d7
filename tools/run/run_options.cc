#include "run/run_options.h"

#include <unistd.h>

#include <algorithm>
#include <functional>

#include "imp/error.h"
#include "imp/mcap/mcap.h"
#include "imp/transport/transport.h"
#include "runtime/cli.h"
#include "runtime/qos_profile.h"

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

/// `parse` for the value of option `name`, with its imp::Error turned into the CLI11 error
/// that imp::cli::Parse reports as a usage error ("--name: what").
std::function<void(const std::string&)> Parsed(const std::string& name,
                                               std::function<void(const std::string&)> parse) {
  return [name, parse](const std::string& value) {
    try {
      parse(value);
    } catch (const std::exception& e) {
      const std::string what = e.what();
      throw CLI::ValidationError(what.rfind(name + ":", 0) == 0 ? what : name + ": " + what);
    }
  };
}

void CheckVendor(const std::string& name) {
  try {
    transport::ParseVendor(name);
  } catch (const std::exception&) {
    throw Error("unknown vendor '" + name + "' (expected fastdds or cyclone)");
  }
}

}  // namespace

const std::vector<std::string>& SystemComponents() {
  static const std::vector<std::string> names = {"plant", "force_sensor", "joint_io",
                                                 "trajectory_generator", "impedance_controller"};
  return names;
}

const std::string& RunOptions::VendorOf(const std::string& name) const {
  const auto v = vendors.find(name);
  return v == vendors.end() ? default_vendor : v->second;
}

void AddRunOptions(CLI::App& app, RunOptions& o) {
  // As before CLI11: an option given twice takes its last value (imp_deploy appends overrides).
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_option("--config", o.config, "system configuration")
      ->type_name("FILE")
      ->capture_default_str();
  app.add_option("--qos", o.qos, "QoS file (default: qos.yaml beside the configuration)")
      ->type_name("FILE");
  app.add_option("--profile", o.profile,
                 "plant profile (ideal, rig or a path; default: the configuration's)")
      ->type_name("NAME");
  app.add_option_function<std::string>(
         "--law", Parsed("--law",
                         [&o](const std::string& v) {
                           o.all_laws = v == "all";
                           o.laws = o.all_laws ? std::vector<Law>{Law::kPd, Law::kTanhD,
                                                                  Law::kHogan}
                                               : std::vector<Law>{ParseLaw(v)};
                         }),
         "pd, tanhd, hogan or all (default: all)")
      ->type_name("LAW");
  app.add_option_function<std::string>("--clock",
                                       Parsed("--clock",
                                              [&o](const std::string& v) {
                                                runtime::ParseClockMode(v);
                                                o.clock = v;
                                              }),
                                       "lockstep (default) or wall")
      ->type_name("MODE");
  app.add_option_function<std::string>("--vendor",
                                       Parsed("--vendor",
                                              [&o](const std::string& v) {
                                                CheckVendor(v);
                                                o.default_vendor = v;
                                              }),
                                       "fastdds (default) or cyclone for every process")
      ->type_name("NAME");
  app.add_option_function<std::string>(
         "--vendors",
         Parsed("--vendors",
                [&o](const std::string& v) {
                  size_t start = 0;
                  while (start < v.size()) {
                    const size_t comma = v.find(',', start);
                    const std::string item = v.substr(start, comma - start);
                    const size_t eq = item.find('=');
                    if (eq == std::string::npos)
                      throw Error("expected NAME=VENDOR, got '" + item + "'");
                    const std::string name = item.substr(0, eq);
                    if (!IsComponent(name)) throw Error("unknown process '" + name + "'");
                    try {
                      CheckVendor(item.substr(eq + 1));
                    } catch (const Error& e) {
                      throw Error(name + ": " + e.what());
                    }
                    o.vendors[name] = item.substr(eq + 1);
                    if (comma == std::string::npos) break;
                    start = comma + 1;
                  }
                }),
         "per process, e.g. plant=cyclone,force_sensor=cyclone")
      ->type_name("LIST");
  app.add_option_function<std::string>(
         "--domain",
         Parsed("--domain",
                [&o](const std::string& v) {
                  o.domain = static_cast<int>(runtime::ParseIntOption("--domain", v, 0, 230));
                }),
         "DDS domain id (default: 0)")
      ->type_name("N");
  app.add_option("--logs", o.logs, "one log per process and law (default: /tmp)")
      ->type_name("DIR");
  app.add_flag("--json", o.json, "also print one JSON object per run");
  app.add_option_function<std::string>(
         "--timeout",
         Parsed("--timeout",
                [&o](const std::string& v) {
                  o.timeout_s = runtime::ParseDoubleOption("--timeout", v, 0.0, 1e6);
                }),
         "give up on a run after S seconds (default: 600)")
      ->type_name("S");
  app.add_option("--pause", o.faults.pause,
                 "fault injection: freeze process NAME (SIGSTOP) T s after the run command, for "
                 "D s, then continue it (SIGCONT)")
      ->type_name("NAME@T:D");
  app.add_option("--kill", o.faults.kill,
                 "fault injection: SIGKILL process NAME T s after the run command; the run then "
                 "lasts timing.duration_s of wall time and is judged by the plant's ground truth "
                 "(fault_* fields in the JSON)")
      ->type_name("NAME@T");
  app.add_option("--restart", o.faults.restart,
                 "after --kill: start process NAME again T s after the run command")
      ->type_name("NAME@T");
  app.add_option_function<std::string>(
         "--rearm",
         Parsed("--rearm",
                [&o](const std::string& v) {
                  o.faults.rearm_at_s = runtime::ParseDoubleOption("--rearm", v, 0.0, 1e6);
                }),
         "send ModeCommand run again (an explicit re-arm) T s after the run command, or as soon "
         "after as a restarted process is ready")
      ->type_name("T");
  app.add_option("--at", o.faults.at,
                 "fault injection: run /bin/sh -c COMMAND T s after the run command (repeatable; "
                 "e.g. a link cut); the first one is the fault's instant")
      ->type_name("T:COMMAND")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--interface", o.interface_address,
                 "own DDS participant on this IPv4 interface only (spread systems)")
      ->type_name("ADDR");
  app.add_option("--peer", o.peers, "own unicast discovery peer on another host (repeatable)")
      ->type_name("ADDR")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_flag("--multicast", o.multicast, "with --interface: multicast discovery too");
  app.add_option("--discovery-server", o.discovery_servers,
                 "own discovery through this server only (repeatable)")
      ->type_name("IPV4:PORT")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option_function<std::string>(
         "--launch",
         Parsed("--launch",
                [&o](const std::string& v) {
                  o.plan = LoadLaunchPlan(v);
                  for (const auto& [name, pattern] : o.plan) {
                    if (!IsComponent(name)) throw Error(v + ": unknown process '" + name + "'");
                  }
                }),
         "how to start each process (wrappers, extra options; see launch_plan.h)")
      ->type_name("FILE");
  app.add_option("--status-file", o.status_file,
                 "keep the state of the run (phase, each process's mode) in PATH")
      ->type_name("PATH");
  app.add_option("--record", o.record,
                 "record every topic with imp_record into FILE (MCAP; with several laws "
                 "FILE_<law>.mcap); the run starts once the recorder is ready")
      ->type_name("FILE");
  app.add_option_function<std::string>("--record-compression",
                                       Parsed("--record-compression",
                                              [&o](const std::string& v) {
                                                mcap::ParseCompression(v);
                                                o.record_compression = v;
                                              }),
                                       "none, zstd (default) or lz4")
      ->type_name("NAME");
  app.add_option_function<std::string>(
         "--idle-poll",
         Parsed("--idle-poll",
                [&o](const std::string& v) {
                  o.idle_poll = runtime::ParseOnOffOption("--idle-poll", v);
                }),
         "wall mode: keep every CPU out of its idle halt during the run with one SCHED_IDLE "
         "spinning thread per CPU, like the kernel's idle=poll (default: on; see docs/qos.md)")
      ->type_name("on|off");
  app.add_option_function<std::string>(
         "--stall-probe",
         Parsed("--stall-probe",
                [&o](const std::string& v) {
                  o.stall_probe = runtime::ParseOnOffOption("--stall-probe", v);
                }),
         "wall mode: measure during the run how late this machine wakes a SCHED_FIFO 99 thread "
         "on each CPU (every 0.5 ms), reported as host_late_* in the JSON: the platform's share "
         "of any deadline miss (default: on)")
      ->type_name("on|off");
}

void CheckRunOptions(RunOptions& o) {
  if (o.qos.empty()) o.qos = Directory(o.config) + "/qos.yaml";
  if (::access(o.logs.c_str(), W_OK | X_OK) != 0)
    throw Error("--logs " + o.logs + ": not a writable folder");
  if (!o.record.empty() && ::access(Directory(o.record).c_str(), W_OK | X_OK) != 0) {
    throw Error("--record " + o.record + ": folder " + Directory(o.record) +
                " does not exist or is not writable");
  }
}

}  // namespace imp::tools
