// joint_io's safety layer: each refusal reason, the safe-stop threshold, the safe torque, re-arm.

#include "joint_io/safety_monitor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace imp {
namespace {

const std::string kController = "impedance_controller";
constexpr double kH = 0.0025;
constexpr std::uint64_t kMs = 1000000;

class SafetyMonitorTest : public ::testing::Test {
 protected:
  SafetyMonitor monitor{SafetyConfig{}, TwoLinkParameters{}, Vec2(150, 15), kH};
  CommandView Valid(std::uint64_t seq, std::uint64_t stamp) const {
    return {seq, stamp, Vec2(10, 1), &kController};
  }
};

TEST_F(SafetyMonitorTest, AcceptsAFreshValidAnswer) {
  EXPECT_EQ(monitor.Check(Valid(7, 100 * kMs), 7, 100 * kMs, 101 * kMs), SafetyEvent::kNone);
}

TEST_F(SafetyMonitorTest, RefusesEachKindOfBadCommand) {
  CommandView c = Valid(7, 100 * kMs);
  c.tau_Nm(0) = NAN;
  EXPECT_EQ(monitor.Check(c, 7, 100 * kMs, 101 * kMs), SafetyEvent::kNonFinite);
  c.tau_Nm = Vec2(10, 151);  // > 10 × 15 N·m
  EXPECT_EQ(monitor.Check(c, 7, 100 * kMs, 101 * kMs), SafetyEvent::kOutOfRange);
  const std::string rogue = "rogue";
  c = Valid(7, 100 * kMs);
  c.source = &rogue;
  EXPECT_EQ(monitor.Check(c, 7, 100 * kMs, 101 * kMs), SafetyEvent::kWrongSource);
  // Answers an older JointState, or arrives later than 2 periods after its stamp.
  EXPECT_EQ(monitor.Check(Valid(6, 97 * kMs), 7, 100 * kMs, 101 * kMs), SafetyEvent::kStale);
  EXPECT_EQ(monitor.Check(Valid(7, 100 * kMs), 7, 100 * kMs, 106 * kMs), SafetyEvent::kStale);
  // Lockstep (now = 0): no age check.
  EXPECT_EQ(monitor.Check(Valid(7, 100 * kMs), 7, 100 * kMs, 0), SafetyEvent::kNone);
  monitor.Record(SafetyEvent::kNone, 9);
  EXPECT_EQ(monitor.Check(Valid(8, 100 * kMs), 8, 100 * kMs, 101 * kMs),
            SafetyEvent::kSequenceBackwards);
}

TEST_F(SafetyMonitorTest, LostLivelinessTripsAtOnceAndOnlyReArmLeaves) {
  EXPECT_FALSE(monitor.Record(SafetyEvent::kNone, 1));
  monitor.Trip(SafetyEvent::kLivelinessLost);
  EXPECT_TRUE(monitor.safe_stopped());
  EXPECT_EQ(monitor.reason(), SafetyEvent::kLivelinessLost);
  EXPECT_STREQ(SafetyEventName(monitor.reason()), "controller liveliness lost");
  monitor.Trip(SafetyEvent::kMissed);  // already held: the first reason stays
  EXPECT_EQ(monitor.reason(), SafetyEvent::kLivelinessLost);
  EXPECT_TRUE(monitor.Record(SafetyEvent::kNone, 2));  // valid commands do not resume
  monitor.Rearm();
  EXPECT_FALSE(monitor.Record(SafetyEvent::kNone, 3));
}

TEST_F(SafetyMonitorTest, OneMissIsAnEventAStreamOfThemASafeStop) {
  EXPECT_FALSE(monitor.Record(SafetyEvent::kMissed, 1));
  EXPECT_FALSE(monitor.Record(SafetyEvent::kNone, 2));  // the count restarts
  EXPECT_FALSE(monitor.Record(SafetyEvent::kMissed, 3));
  EXPECT_FALSE(monitor.Record(SafetyEvent::kNonFinite, 4));
  EXPECT_FALSE(monitor.Record(SafetyEvent::kMissed, 5));
  EXPECT_TRUE(monitor.Record(SafetyEvent::kMissed, 6));  // fourth in a row
  EXPECT_EQ(monitor.reason(), SafetyEvent::kMissed);
  EXPECT_EQ(monitor.missed(), 4u);
  EXPECT_EQ(monitor.rejected(), 1u);
  // Valid commands do not resume motion: only re-arm does.
  EXPECT_TRUE(monitor.Record(SafetyEvent::kNone, 7));
  monitor.Rearm();
  EXPECT_FALSE(monitor.Record(SafetyEvent::kNone, 8));
}

TEST_F(SafetyMonitorTest, SafeTorqueHoldsTheArmAgainstGravityAndDamps) {
  const TwoLinkParameters arm;
  const Vec2 q(1.2, -0.4);
  EXPECT_LT((monitor.SafeTorque(q, Vec2::Zero()) - Gravity(arm, q)).norm(), 1e-12);
  const Vec2 moving = monitor.SafeTorque(q, Vec2(0.5, -1.0));
  EXPECT_LT(moving(0), Gravity(arm, q)(0));  // opposes the motion
  EXPECT_GT(moving(1), Gravity(arm, q)(1));
  EXPECT_LE(monitor.SafeTorque(q, Vec2(100, 100)).cwiseAbs().maxCoeff(), 150.0);  // Table 1
}

}  // namespace
}  // namespace imp
