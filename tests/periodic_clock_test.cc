// PeriodicClock after a pause: every period boundary that passed is counted, none is replayed.

#include "runtime/periodic_clock.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace imp::runtime {
namespace {

TEST(PeriodicClock, APauseCountsEveryBoundaryItSkippedAndReplaysNone) {
  constexpr std::uint64_t kPeriodNs = 1'000'000;  // 1 ms
  const std::uint64_t started = MonotonicNs();
  PeriodicClock clock(kPeriodNs);
  ASSERT_TRUE(clock.WaitNext() || clock.overruns() > 0);
  const std::uint64_t before = clock.overruns();
  const std::uint64_t paused_from = MonotonicNs();
  std::this_thread::sleep_for(std::chrono::milliseconds(12));  // the pause under test
  const std::uint64_t paused_ns = MonotonicNs() - paused_from;
  EXPECT_FALSE(clock.WaitNext());  // late: the boundary is skipped, not slept to
  const std::uint64_t skipped = clock.overruns() - before;
  // At least every whole period of the pause; at most every boundary since the clock started
  // (a late first wake-up, on a loaded machine, leaves its boundaries unserved too).
  EXPECT_GE(skipped, paused_ns / kPeriodNs - 1) << "pause " << paused_ns / 1e6 << " ms";
  EXPECT_LE(skipped, (MonotonicNs() - started) / kPeriodNs + 1);
  // Re-phased to now: the next tick is a period from here, not a burst of missed ones.
  // (Unless this thread was preempted again before asking: then that is an overrun too.)
  const std::uint64_t t0 = MonotonicNs();
  if (clock.WaitNext()) {
    EXPECT_GE(MonotonicNs() - t0, kPeriodNs / 2);
  }
}

}  // namespace
}  // namespace imp::runtime
