#pragma once
// Which deadline misses the host's own pauses explain: each miss a process timed
// (MissTimeline) set against the late wake-ups of the stall probe's real-time threads
// (StallProbe), docs/qos.md "Which misses the host explains".

#include <cstdint>
#include <vector>

#include "runtime/miss_timeline.h"

namespace imp::runtime {

/// A real-time thread that woke `late_ns` after it was due, at `woke_ns` [ns, CLOCK_MONOTONIC]:
/// for [woke_ns - late_ns, woke_ns] the machine did not run it. Of that, `queued_ns` it was
/// runnable but kept waiting by this kernel's own scheduler (its schedstat run delay: a
/// higher-priority thread, the time Linux reserves for normal tasks when real-time ones
/// saturate a CPU, non-preemptible kernel work); the rest its wake-up itself came late (the
/// hypervisor, the timer, an idle halt).
struct HostPause {
  std::uint64_t woke_ns = 0;
  std::uint64_t late_ns = 0;
  std::uint64_t queued_ns = 0;
};

/// What counts as an explanation. A miss noticed at t is explained by a pause of at least
/// `min_pause_ns` that overlaps [t - before_ns, t + after_ns]: `before_ns` covers the longest
/// deadline and the periods between a miss and its noting, `after_ns` the probe's own period
/// (it sees a pause only when it wakes).
struct AttributionRule {
  std::uint64_t min_pause_ns = 0;
  std::uint64_t before_ns = 0;
  std::uint64_t after_ns = 0;
};

/// The rule for a loop of period h_s whose longest deadline is deadline_s, with a probe that
/// wakes every probe_period_s: pauses of at least h/2, a window of deadline + 2 h before
/// (a miss is noted by the next cycle) and one probe period after. Preconditions: all > 0.
AttributionRule RuleFor(double h_s, double deadline_s, double probe_period_s);

/// Misses explained and not, of the timed ones.
struct MissAttribution {
  std::uint64_t timed = 0;      ///< misses with a time (the sum of the events' counts)
  std::uint64_t explained = 0;  ///< of which a pause explains
  /// Of the explained, those whose pauses were mostly the probe kept queued by this kernel's
  /// scheduler (no pause whose wake-up itself came late by min_pause_ns explains them).
  std::uint64_t explained_queued = 0;
  std::uint64_t unexplained() const { return timed - explained; }
  /// The times of the first unexplained events (at most kListed), in order.
  static constexpr std::size_t kListed = 20;
  std::vector<std::uint64_t> unexplained_ns;
};

/// Sets every event of `misses` against `pauses` (in any order) by `rule`.
MissAttribution AttributeMisses(const std::vector<MissEvent>& misses, std::vector<HostPause> pauses,
                                const AttributionRule& rule);

}  // namespace imp::runtime
