#pragma once
// The common shell of every process: command line (CLI11), its own configuration (checked
// before any DDS entity exists), participant, stop on SIGINT/SIGTERM, exit status.
//
// Exit status: 0 after a requested stop, a finished task, --help or --version; 1 on a runtime
// failure (DDS, device); 2 on a bad command line or configuration.

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "imp/cli/data_dir.h"
#include "imp/contract/qos_profile.h"
#include "imp/system_file.h"
#include "imp/transport/transport.h"
#include "runtime/log.h"
#include "runtime/stop_signal.h"

namespace imp::runtime {

/// What every process is started with (the common options).
struct ProcessOptions {
  std::string config_path = cli::DefaultConfigPath();
  std::string qos_path;  ///< Default: qos.yaml beside the configuration.
  transport::Vendor vendor = transport::Vendor::kFastDds;
  int domain_id = 0;
  contract::ClockMode clock = contract::ClockMode::kLockstep;
  std::string profile;             ///< Plant profile override (plant and main job only).
  std::string law;                 ///< Law override (controller and main job).
  std::vector<std::string> peers;  ///< Extra unicast discovery peers (other hosts).
  std::string interface_address;   ///< --interface: the one IPv4 address DDS binds to.
  bool multicast = false;          ///< --multicast: SPDP multicast too (with --interface).
  /// --discovery-server: discover only through these servers ("IPv4:PORT"), as their client.
  std::vector<std::string> discovery_servers;
  bool loopback_only = true;
  std::string security_folder;  ///< --security: this process's identity folder; empty: none
  /// --miss-timeline: where the times of its deadline misses go at exit; empty: not kept.
  std::string miss_timeline;
  /// --observers: readers beyond the system's own that each of its periodic and state writers
  /// waits for before the process is ready (imp_run --record: 1, the recorder), so that an
  /// observer misses no sample of the run: a writer sends only to the readers it has matched.
  int observers = 0;
};

/// Everything a process body needs, built and validated by RunProcess. The process's own
/// configuration is its loader's result (see the RunProcess overload with a loader).
struct ProcessContext {
  std::string name;
  ProcessOptions options;
  Timing timing;  ///< `timing:` of the system file, shared by every process.
  contract::QosProfile qos;
  StopSignal* stop = nullptr;
  std::unique_ptr<transport::Participant> participant;
};

/// How one process is started, beyond the common options.
struct ProcessSpec {
  ProcessSpec(std::string name_, std::string binary_, std::string description_)
      : name(std::move(name_)), binary(std::move(binary_)), description(std::move(description_)) {}

  std::string name;         ///< In logs, Diagnostics and the participant ("joint_io").
  std::string binary;       ///< In usage errors and --version ("imp_joint_io").
  std::string description;  ///< First line of --help.
  std::string footer;       ///< Last lines of --help (optional).
  /// Declares the process's own options on `app`, bound to the caller's variables; their
  /// values are checked by CLI11 validators (usage error, exit 2).
  std::function<void(CLI::App& app)> add_options;
  /// Called once every option is parsed, before any DDS entity exists: throws imp::Error for a
  /// missing or contradictory option (a usage error, exit 2).
  std::function<void(const ProcessOptions& common)> check;
  /// Loads and validates the process's own section(s) of the system file (imp::Error: exit 2).
  std::function<void(const SystemFile& file, const ProcessOptions& common)> load_config;
  /// --clock wall: SCHED_FIFO priority (with locked memory) that RunProcess enters before the
  /// participant exists (docs/qos.md, "Starting beside a running loop", says why not later);
  /// 0: stay SCHED_OTHER.
  int realtime_priority = 50;
  int socket_receive_buffer_bytes = 0;  ///< ParticipantConfig::socket_receive_buffer_bytes
};

/// Parses the command line, loads the system file (syntax, section names, timing), the QoS file
/// and the process's own configuration, creates the participant and runs `body`, which returns
/// the exit status.
int RunProcess(int argc, char** argv, const ProcessSpec& spec,
               const std::function<int(ProcessContext&)>& body);

/// The same with the process's own configuration: `load(file, options)` returns it (and throws
/// imp::Error for a bad value: exit 2), `body(ctx, config)` runs the process. `spec.load_config`
/// is replaced.
template <typename Load, typename Body>
int RunProcess(int argc, char** argv, ProcessSpec spec, Load load, Body body) {
  using Config =
      decltype(load(std::declval<const SystemFile&>(), std::declval<const ProcessOptions&>()));
  std::optional<Config> config;
  spec.load_config = [&](const SystemFile& file, const ProcessOptions& o) {
    config.emplace(load(file, o));
  };
  return RunProcess(argc, argv, spec, [&](ProcessContext& ctx) { return body(ctx, *config); });
}

}  // namespace imp::runtime
