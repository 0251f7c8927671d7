#pragma once
// Whether a wall run's hold is explained by the machine: a process starved for missed_limit
// periods is rightly held (joint_io cannot tell a starved controller from a dead one), and the
// stall probe (imp_run's SCHED_FIFO 99 thread per CPU) measures such pauses. A whole-machine
// pause is recovered (Stalls.*), but a machine running other real-time work starves one process
// at a time. Shared by the wall-clock tests that judge tracking.

#include <cstdio>
#include <string>

#include "command.h"
#include "experiment/system_config.h"

namespace imp::test {

/// Whether the run's hold was for lost timing (a missed, stale or silent input) rather than for
/// a bad value.
inline bool HeldForTiming(const std::string& json) {
  for (const char* who : {"joint_io_reason", "controller_reason"}) {
    const std::string reason = JsonText(json, who);
    for (const char* timing : {"missed", "stale", "missing", "liveliness lost", "stream lost"}) {
      if (reason.find(timing) != std::string::npos) return true;
    }
  }
  return false;
}

/// The shortest silence that holds the arm [s]: joint_io's missed_limit periods.
inline double HoldAfter_s(const SystemConfig& config) {
  return config.joint_io.safety.missed_limit * config.h_s;
}

/// True, after printing why, if the run `json` was held for timing and its stall probe measured
/// a pause of at least `hold_after_s` (the shortest silence that holds the arm): its tracking
/// then says nothing about the software. Any other hold, or a timing hold without such a pause,
/// is false: the caller judges the run as usual (and fails it).
inline bool HoldExplainedByAMachinePause(const std::string& json, double hold_after_s) {
  const double host_late_s = JsonNumber(json, "host_late_max_us") * 1e-6;
  if (JsonText(json, "safe_by").empty() || !HeldForTiming(json) || !(host_late_s >= hold_after_s))
    return false;
  std::printf(
      "tracking not judged: the arm was held (%s) after the machine paused %.1f ms, over the "
      "%.1f ms of missed commands that hold it\n",
      JsonText(json, "joint_io_reason").c_str(), host_late_s * 1e3, hold_after_s * 1e3);
  return true;
}

}  // namespace imp::test
