// The controller's input checks: invalid samples refused, bounds latched into a safe hold.

#include "impedance_controller/input_guard.h"

#include <gtest/gtest.h>

#include <cmath>

namespace imp {
namespace {

CycleInputs Good(std::uint64_t seq) {
  CycleInputs in;
  in.joint_seq = seq;
  in.q_rad = Vec2(0.1, -0.1);
  in.qd_rad_s = Vec2::Zero();
  in.f_sensor_N = Vec2(1, 0);
  in.x_d_m = Vec2(0.5, -0.5);
  in.xd_d_m_s = in.xdd_d_m_s2 = Vec2::Zero();
  return in;
}

TEST(InputGuard, RefusesInvalidAndStaleSamples) {
  InputGuard guard{InputGuardConfig{}};
  EXPECT_EQ(guard.CheckInputs(Good(5)), InputEvent::kNone);
  EXPECT_EQ(guard.CheckInputs(Good(4)), InputEvent::kInvalidJointState);  // backwards
  CycleInputs in = Good(6);
  in.qd_rad_s(1) = INFINITY;
  EXPECT_EQ(guard.CheckInputs(in), InputEvent::kInvalidJointState);
  in = Good(7);
  in.f_sensor_N(0) = NAN;
  EXPECT_EQ(guard.CheckInputs(in), InputEvent::kInvalidWrench);
  in = Good(8);
  in.xdd_d_m_s2(0) = NAN;
  EXPECT_EQ(guard.CheckInputs(in), InputEvent::kInvalidSetpoint);
  in = Good(9);
  in.wrench_age_periods = 8.5;
  EXPECT_EQ(guard.CheckInputs(in), InputEvent::kStaleInput);
  in = Good(10);
  in.force_in_range = false;
  EXPECT_EQ(guard.CheckInputs(in), InputEvent::kForceOutOfRange);
}

TEST(InputGuard, BoundsOnForceErrorAndSingularity) {
  const InputGuard guard{InputGuardConfig{}};
  EXPECT_EQ(guard.CheckOutcome(Vec2(10, 0), Vec2(0.01, 0), false), InputEvent::kNone);
  EXPECT_EQ(guard.CheckOutcome(Vec2(70, 50), Vec2(0.01, 0), false), InputEvent::kContactForce);
  EXPECT_EQ(guard.CheckOutcome(Vec2(10, 0), Vec2(0.4, 0.4), false), InputEvent::kImpedanceError);
  EXPECT_EQ(guard.CheckOutcome(Vec2(10, 0), Vec2(0.01, 0), true), InputEvent::kNearSingular);
}

TEST(InputGuard, SustainedEventsLatchUntilRearm) {
  InputGuard guard{InputGuardConfig{}};
  EXPECT_FALSE(guard.Record(InputEvent::kStaleInput));
  EXPECT_FALSE(guard.Record(InputEvent::kStaleInput));
  EXPECT_TRUE(guard.Record(InputEvent::kContactForce));
  EXPECT_EQ(guard.reason(), InputEvent::kContactForce);
  EXPECT_TRUE(guard.Record(InputEvent::kNone));  // stays latched
  guard.Rearm();
  EXPECT_FALSE(guard.Record(InputEvent::kNone));
  EXPECT_EQ(guard.rejected(), 3u);
}

}  // namespace
}  // namespace imp
