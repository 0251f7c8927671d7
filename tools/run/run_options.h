#pragma once
// imp_run's command line: every option of `imp_run --help`, filled into RunOptions by CLI11
// (Imp::cli) and checked before anything starts, so that a bad value is a usage error (exit 2)
// and not a failure halfway through a run.

#include <CLI/CLI.hpp>
#include <map>
#include <string>
#include <vector>

#include "imp/cli/data_dir.h"
#include "imp/impedance_law.h"
#include "run/launch_plan.h"

namespace imp::tools {

/// The five processes of the system, in their start order.
const std::vector<std::string>& SystemComponents();
/// The emulated Net F/T box that imp_run starts with --device netft (no DDS Diagnostics).
inline const std::string kNetFtEmulator = "netft_emulator";
/// The emulated I/O box that imp_run starts with --joint-device udp_image (no DDS Diagnostics).
inline const std::string kUdpImageEmulator = "udp_image_emulator";

/// The fault-injection options as given; ParseFaultPlan turns them into timed actions.
struct FaultOptions {
  std::string pause;            ///< --pause NAME@T:D ("" none)
  std::string kill;             ///< --kill NAME@T
  std::string restart;          ///< --restart NAME@T
  double rearm_at_s = -1;       ///< --rearm T [s after the run command]; < 0: none
  std::vector<std::string> at;  ///< --at T:COMMAND, in the given order
};

/// Everything imp_run was asked to do.
struct RunOptions {
  std::string config = cli::DefaultConfigPath();  ///< --config
  std::string qos;                                ///< --qos (default: qos.yaml beside the config)
  std::string profile;                            ///< --profile ("" the configuration's)
  std::vector<Law> laws = {ParseLaw("pd"), ParseLaw("tanhd"), ParseLaw("hogan")};  ///< --law
  bool all_laws = true;                        ///< --law all (record file names get _<law>)
  std::string clock = "lockstep";              ///< --clock lockstep|wall
  std::string default_vendor = "fastdds";      ///< --vendor
  std::map<std::string, std::string> vendors;  ///< --vendors NAME=VENDOR,...
  int domain = 0;                              ///< --domain
  std::string logs;        ///< --logs ("": CheckRunOptions makes a fresh /tmp/imp_run.XXXXXX)
  bool json = false;       ///< --json
  double timeout_s = 600;  ///< --timeout
  FaultOptions faults;
  std::string interface_address;               ///< --interface
  std::vector<std::string> peers;              ///< --peer
  bool multicast = false;                      ///< --multicast
  std::vector<std::string> discovery_servers;  ///< --discovery-server
  LaunchPlan plan;                             ///< --launch
  std::string status_file;                     ///< --status-file
  std::string record;                          ///< --record FILE ("" none)
  /// --security DIR (made by imp_deploy keys): each process uses DIR/<its name>, imp_run itself
  /// DIR/operator and the recorder DIR/recorder. Empty: no DDS Security.
  std::string security;
  std::string record_compression = "zstd";  ///< --record-compression
  bool live = false;                        ///< --live: imp_live beside the run
  std::string live_bind = "127.0.0.1";      ///< --live-bind
  int live_port = 8765;                     ///< --live-port
  /// --observe NAME=PID: processes imp_run did not start that it watches as observers
  /// (imp_deploy's imp_bridge); NAME is lowercase letters and '_'.
  std::vector<std::string> observe;
  std::vector<std::pair<std::string, int>> observed;  ///< --observe parsed by CheckRunOptions
  bool idle_poll = true;                              ///< --idle-poll (wall mode only)
  bool stall_probe = true;                            ///< --stall-probe (wall mode only)
  std::string device;                      ///< --device sim|netft ("" the configuration's)
  std::vector<std::string> emulator_args;  ///< --emulator "ARGS" (netft only), split on spaces
  std::string joint_device;  ///< --joint-device plant|udp_image ("" the configuration's)
  std::vector<std::string> joint_emulator_args;  ///< --joint-emulator "ARGS" (udp_image only)
  std::string study;            ///< --study FILE: a Monte Carlo study (design/study.h); "" none
  int runs = 0;                 ///< --runs N (with --study)
  unsigned long long seed = 1;  ///< --seed S (with --study): imp_design sweep's seed

  bool wall() const { return clock == "wall"; }
  bool netft() const { return device == "netft"; }
  bool udp_image() const { return joint_device == "udp_image"; }
  /// The vendor of process `name` (--vendors, else --vendor).
  const std::string& VendorOf(const std::string& name) const;
};

/// The identity folder of `identity` under --security (DIR/identity); empty without security.
std::string SecurityFolder(const RunOptions& o, const std::string& identity);

/// Declares every option of imp_run on `app`, each writing into `o`. A value that does not
/// parse (a range, an unknown name, a launch plan that does not load) is a CLI11 usage error.
void AddRunOptions(CLI::App& app, RunOptions& o);

/// The checks that need several options or the file system, after parsing: fills in the
/// default --qos, refuses an unwritable --logs or --record folder and an address that is not
/// IPv4. Throws imp::Error.
void CheckRunOptions(RunOptions& o);

/// Without --logs: creates a fresh folder /tmp/imp_run.XXXXXX into `o.logs` (concurrent runs
/// never share or quote each other's logs) and says so on stderr. Called once every check has
/// passed. Throws imp::Error.
void CreateLogFolder(RunOptions& o);

}  // namespace imp::tools
