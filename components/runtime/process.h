#pragma once
// The common shell of every process: command line, configuration (checked before any DDS
// entity exists), participant, stop on SIGINT/SIGTERM, exit status.
//
// Exit status: 0 after a requested stop or a finished task, 1 on a runtime failure (DDS,
// device), 2 on bad command line or configuration.

#include <functional>
#include <memory>
#include <string>

#include "experiment/system_config.h"
#include "imp/contract/qos_profile.h"
#include "imp/transport/transport.h"
#include "runtime/stop_signal.h"

namespace imp::runtime {

/// What every process is started with.
struct ProcessOptions {
  std::string config_path = IMP_DEFAULT_CONFIG;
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
};

/// Everything a process body needs, built and validated by RunProcess.
struct ProcessContext {
  std::string name;
  ProcessOptions options;
  SystemConfig config;
  contract::QosProfile qos;
  StopSignal* stop = nullptr;
  std::unique_ptr<transport::Participant> participant;
};

/// Options of one process beyond the common ones, and whether it asks for real-time scheduling.
struct ExtraOptions {
  std::vector<std::string> flags;  ///< options without a value (e.g. "--best-effort")
  /// Called with an option that is not common (value empty for a flag); returns false if it is
  /// unknown, throws imp::Error for a bad value.
  std::function<bool(const std::string& option, const std::string& value)> handle;
  /// Called once every option is parsed, before any DDS entity exists: throws imp::Error for a
  /// missing or contradictory option (exit status 2, like any other usage error).
  std::function<void(const ProcessOptions& common)> check;
  /// --clock wall: SCHED_FIFO priority to try (with locked memory); 0: stay SCHED_OTHER.
  int realtime_priority = 50;
  int socket_receive_buffer_bytes = 0;  ///< ParticipantConfig::socket_receive_buffer_bytes
};

/// Parses options, loads and checks configuration, creates the participant and runs `body`,
/// which returns the exit status. `usage` is printed for --help and on usage errors.
int RunProcess(int argc, char** argv, const std::string& name, const std::string& usage,
               const std::function<int(ProcessContext&)>& body, const ExtraOptions& extra = {});

/// "NAME: message" on stderr, flushed.
void Log(const std::string& name, const std::string& message);

}  // namespace imp::runtime
