// force_sensor's wall-clock gate: a device sample is published (held) while younger than
// stale_after, then withheld until a new one arrives.

#include "force_sensor/ft_freshness.h"

#include <gtest/gtest.h>

namespace imp {
namespace {

constexpr std::uint64_t kMs = 1000000;

TEST(FtFreshness, HoldsASampleUntilItIsStaleThenWithholdsIt) {
  FtFreshness f(10 * kMs);
  FreshnessDecision d = f.Judge(100 * kMs, 100 * kMs);
  EXPECT_TRUE(d.publish);
  EXPECT_TRUE(d.new_sample);
  d = f.Judge(100 * kMs, 110 * kMs);  // one lost datagram: the same sample again
  EXPECT_TRUE(d.publish);
  EXPECT_FALSE(d.new_sample);
  d = f.Judge(100 * kMs, 111 * kMs);
  EXPECT_FALSE(d.publish);
  EXPECT_TRUE(d.became_stale);
  EXPECT_TRUE(f.stale());
  d = f.Judge(100 * kMs, 200 * kMs);
  EXPECT_FALSE(d.publish);
  EXPECT_FALSE(d.became_stale);  // once per spell
  d = f.Judge(201 * kMs, 202 * kMs);
  EXPECT_TRUE(d.publish);
  EXPECT_TRUE(d.recovered);
  EXPECT_TRUE(d.new_sample);
  EXPECT_FALSE(f.stale());
}

}  // namespace
}  // namespace imp
