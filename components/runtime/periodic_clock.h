#pragma once
// A fixed-rate tick on CLOCK_MONOTONIC with absolute-time sleeps (clock_nanosleep
// TIMER_ABSTIME), so that periods do not drift, with overrun counting.

#include <cstdint>
#include <ctime>

namespace imp::runtime {

/// Nanoseconds on CLOCK_MONOTONIC.
std::uint64_t MonotonicNs();
/// Nanoseconds on CLOCK_REALTIME (since the epoch): the log time of recordings.
std::uint64_t RealtimeNs();

class PeriodicClock {
 public:
  explicit PeriodicClock(std::uint64_t period_ns);
  /// Sleeps until the next period boundary. If that boundary has already passed (the cycle
  /// overran, or the process was paused) it is skipped, every boundary that passed unserved is
  /// counted, and the clock re-phases to now (no backlog is replayed); returns false then.
  bool WaitNext();
  /// Period boundaries skipped so far (a pause of T s counts about T / period).
  std::uint64_t overruns() const { return overruns_; }
  std::uint64_t period_ns() const { return period_ns_; }
  /// Start of the current period [ns, CLOCK_MONOTONIC].
  std::uint64_t now_tick_ns() const { return next_ns_ - period_ns_; }

 private:
  std::uint64_t period_ns_;
  std::uint64_t next_ns_;
  std::uint64_t overruns_ = 0;
};

}  // namespace imp::runtime
