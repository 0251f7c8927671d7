#pragma once
// The run's deadline misses set against the host's pauses: every process's miss timeline
// (written at its exit, --miss-timeline) read back and attributed with the stall probe's late
// wake-ups (runtime/miss_attribution.h; docs/qos.md "Which misses the host explains").

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "imp/contract/messages.h"
#include "runtime/miss_attribution.h"

namespace imp::tools {

/// Misses of one wall run: explained, unexplained, and those without a time.
struct MissReport {
  runtime::MissAttribution attribution;
  /// Counted by the processes (their final Diagnostics) but not timed: a timeline that is
  /// missing (a process killed, or on a remote host), or full.
  std::uint64_t untimed = 0;
  std::vector<std::string> missing;  ///< "name: why" for each timeline not read
  std::uint64_t run_start_ns = 0;    ///< the run command [ns, CLOCK_MONOTONIC]
};

/// The timeline file of process `name` under the run's log prefix ("LOGS/pd_").
std::string MissTimelinePath(const std::string& log_prefix, const std::string& name);

/// Reads the timeline of each process in `diagnostics` under `log_prefix` and attributes their
/// misses to `pauses` by `rule`. A timeline that cannot be read is listed in `missing`, and the
/// misses its Diagnostics counted are untimed.
MissReport AttributeRunMisses(const std::string& log_prefix,
                              const std::map<std::string, msg::Diagnostics>& diagnostics,
                              const std::vector<runtime::HostPause>& pauses,
                              const runtime::AttributionRule& rule, std::uint64_t run_start_ns);

}  // namespace imp::tools
