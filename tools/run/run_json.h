#pragma once
// imp_run's per-run JSON object (--json), written with nlohmann-json: the in-process
// reproduction's summary (experiment/run_report.h) first, unchanged, then the transport's
// figures, the platform's and each process's, and the fault verdict. Tests and deploy scripts
// read these keys.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiment/run_report.h"
#include "imp/contract/messages.h"
#include "run/child_process.h"
#include "run/fault_judge.h"
#include "run/miss_report.h"
#include "runtime/stall_probe.h"

namespace imp::tools {

/// How complete the recording is up to the fault (--record with a fault).
struct RecordingBeforeFault {
  std::uint64_t streams = 0;  ///< counted streams seen before the fault
  std::uint64_t states = 0;   ///< ControllerStates imp_run received before it
  std::uint64_t gaps = 0;     ///< samples of either missing from the file
};

/// Everything one run reports.
struct RunRecord {
  RunSummary summary;
  std::string clock;
  std::uint64_t received = 0, expected = 0;             ///< ControllerStates
  std::map<std::string, msg::Diagnostics> diagnostics;  ///< the final ones
  double steps_per_s = 0;
  int idle_poll_cpus = 0;
  /// Remote participants imp_run's own participant has refused so far (DDS Security,
  /// imp/transport/refusals.h: counted on Fast DDS; Cyclone 0.10 reports none).
  std::uint64_t refused_participants = 0;
  std::optional<runtime::StallSummary> platform;  ///< the stall probe's (wall mode)
  std::optional<MissReport> misses;  ///< the misses set against the probe's pauses (wall mode)
  std::vector<std::pair<std::string, ChildProcess::Usage>> usage;  ///< per process, start order
  FaultVerdict verdict;
  std::optional<RecordingBeforeFault> recording;
  /// With --record: how the recorder ended during the run ("" it recorded to the end).
  std::optional<std::string> recorder_failure;
  /// Every observer that failed (recorder, live, bridge): (name, how).
  std::vector<std::pair<std::string, std::string>> observer_failures;
  /// Why the run ended before its task did ("" it did not): a dead imp_bridge in lockstep.
  std::string stopped_early;
  /// imp_run's Diagnostics about them as its own reader received them: component → reason.
  std::map<std::string, std::string> observer_reports;
};

/// The JSON object of one run, keys in a fixed order ("law" first, the scores before "clock").
nlohmann::ordered_json RunJson(const RunRecord& r);

}  // namespace imp::tools
