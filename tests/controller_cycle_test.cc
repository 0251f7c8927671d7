// The controller's whole cycle without DDS, case by case: the law's answer, refused samples,
// stale inputs, safe stop and hold, re-arm only on request, mode changes and counters, the
// JointState stream falling silent.

#include "impedance_controller/controller_cycle.h"

#include <gtest/gtest.h>

#include <cmath>

#include "imp/safe_hold.h"

namespace imp {
namespace {

ControllerCycleConfig Config() {
  ControllerCycleConfig c;
  c.controller.guard.event_limit = 3;
  return c;
}

ControllerCycleInput Good(std::uint64_t seq) {
  ControllerCycleInput in;
  in.joint_seq = seq;
  in.joint.t_s = static_cast<double>(seq) * 0.0025;
  in.joint.q_rad = Vec2(1.2, -0.3);
  in.joint.qd_rad_s = Vec2(0.2, -0.05);
  in.f_sensor_N = Vec2(3.0, 0.5);
  in.setpoint.x_d_m = Vec2(0.99, -0.4);
  in.setpoint.xd_d_m_s = Vec2(0.05, 0.1);
  in.setpoint.xdd_d_m_s2 = Vec2(0.01, 0.02);
  return in;
}

// Far from the setpoint: ‖ξ‖ beyond max_impedance_error_m (0.5 m) with sane inputs.
ControllerCycleInput FarOff(std::uint64_t seq) {
  ControllerCycleInput in = Good(seq);
  in.setpoint.x_d_m = Vec2(-0.5, 0.5);
  return in;
}

Vec2 Hold(const ControllerCycleConfig& c, const ControllerCycleInput& in) {
  return SafeHoldTorque(c.nominal, c.hold.damping_Nms_rad, c.hold.tau_limit_Nm, in.joint.q_rad,
                        in.joint.qd_rad_s);
}

TEST(ControllerCycle, AValidCycleAnswersWithTheLawsTorque) {
  const ControllerCycleConfig c = Config();
  ControllerCycle cycle(c);
  ImpedanceController reference(c.nominal, c.controller);
  for (std::uint64_t k = 0; k < 5; ++k) {
    const ControllerCycleInput in = Good(k);
    const ControllerCycleOutput out = cycle.Update(in);
    const ControllerOutput expected = reference.Update({in.joint, in.f_sensor_N, in.setpoint});
    ASSERT_TRUE(out.tau_Nm.has_value());
    EXPECT_EQ(*out.tau_Nm, expected.tau_Nm);  // bit-identical: lockstep depends on it
    EXPECT_EQ(out.state.tau_Nm, expected.tau_Nm);
    EXPECT_EQ(out.state.error.xi, expected.error.xi);
    EXPECT_EQ(out.state.V, expected.V);
    EXPECT_EQ(out.event, InputEvent::kNone);
    EXPECT_FALSE(out.safe_stopped);
    EXPECT_EQ(out.samples_rejected, 0u);
    EXPECT_EQ(out.deadline_missed, 0u);
    EXPECT_EQ(out.started, k == 0);  // the first answer sets the process running
    EXPECT_FALSE(out.rearmed || out.stopped);
  }
}

TEST(ControllerCycle, RefusesInvalidSamplesWithoutAnswering) {
  ControllerCycle cycle(Config());
  ControllerCycleInput in = Good(1);
  in.joint.qd_rad_s(1) = INFINITY;
  ControllerCycleOutput out = cycle.Update(in);
  EXPECT_FALSE(out.tau_Nm.has_value());
  EXPECT_EQ(out.event, InputEvent::kInvalidJointState);
  EXPECT_EQ(out.samples_rejected, 1u);
  EXPECT_TRUE(out.report_event);
  EXPECT_FALSE(out.started);  // no answer yet

  in = Good(2);
  in.f_sensor_N(0) = NAN;
  out = cycle.Update(in);
  EXPECT_FALSE(out.tau_Nm.has_value());
  EXPECT_EQ(out.event, InputEvent::kInvalidWrench);

  ASSERT_TRUE(cycle.Update(Good(3)).tau_Nm.has_value());  // a valid one resets the streak
  in = Good(4);
  in.setpoint.xdd_d_m_s2(0) = NAN;
  out = cycle.Update(in);
  EXPECT_FALSE(out.tau_Nm.has_value());
  EXPECT_EQ(out.event, InputEvent::kInvalidSetpoint);

  out = cycle.Update(Good(2));  // JointState sequence going backwards
  EXPECT_FALSE(out.tau_Nm.has_value());
  EXPECT_EQ(out.event, InputEvent::kInvalidJointState);
  EXPECT_FALSE(cycle.safe_stopped());  // 2 in a row since the valid one: below the limit
}

TEST(ControllerCycle, ThreeRefusalsInARowEngageTheSafeStopHoldOnTheNextAnswer) {
  const ControllerCycleConfig c = Config();
  ControllerCycle cycle(c);
  ASSERT_TRUE(cycle.Update(Good(1)).tau_Nm);
  for (std::uint64_t k = 2; k <= 4; ++k) {
    ControllerCycleInput in = Good(k);
    in.f_sensor_N(1) = NAN;
    const ControllerCycleOutput out = cycle.Update(in);
    EXPECT_FALSE(out.tau_Nm.has_value());
    EXPECT_FALSE(out.stopped);  // a refusal never moves the mode: no answer is sent
  }
  EXPECT_TRUE(cycle.safe_stopped());
  const ControllerCycleInput in = Good(5);
  const ControllerCycleOutput out = cycle.Update(in);
  ASSERT_TRUE(out.tau_Nm.has_value());
  EXPECT_EQ(*out.tau_Nm, Hold(c, in));
  EXPECT_TRUE(out.safe_stopped);
  EXPECT_FALSE(out.stopped);  // entered while refusing; the cycle that entered it did not answer
}

TEST(ControllerCycle, SustainedOutcomeEventsStopAndHoldWithSafeHoldTorque) {
  const ControllerCycleConfig c = Config();
  ControllerCycle cycle(c);
  EXPECT_EQ(cycle.Update(FarOff(1)).event, InputEvent::kImpedanceError);
  ControllerCycleOutput out = cycle.Update(FarOff(2));
  EXPECT_FALSE(out.safe_stopped);
  EXPECT_EQ(*out.tau_Nm, out.state.tau_Nm);  // events below the limit: the law still acts
  out = cycle.Update(FarOff(3));
  EXPECT_TRUE(out.stopped);
  EXPECT_TRUE(out.safe_stopped);
  EXPECT_EQ(out.stop_reason, InputEvent::kImpedanceError);
  EXPECT_EQ(*out.tau_Nm, Hold(c, FarOff(3)));
  EXPECT_NE(out.state.tau_Nm, *out.tau_Nm);  // the state reports the law's τ beside the hold
  EXPECT_EQ(out.samples_rejected, 0u);       // answered: an event, not a refused sample
  out = cycle.Update(Good(4));               // good inputs again: still held, no new transition
  EXPECT_TRUE(out.safe_stopped);
  EXPECT_FALSE(out.stopped);
  EXPECT_EQ(*out.tau_Nm, Hold(c, Good(4)));
  EXPECT_EQ(ControllerSafeStopReason(7.5, InputEvent::kImpedanceError),
            "safe stop at t=7.500000 s: impedance error beyond its bound");
}

TEST(ControllerCycle, ReArmsOnlyOnAnExplicitRequest) {
  const ControllerCycleConfig c = Config();
  ControllerCycle cycle(c);
  for (std::uint64_t k = 1; k <= 3; ++k) cycle.Update(FarOff(k));
  ASSERT_TRUE(cycle.safe_stopped());
  for (std::uint64_t k = 4; k <= 10; ++k) EXPECT_TRUE(cycle.Update(Good(k)).safe_stopped);
  ControllerCycleInput in = Good(11);
  in.rearm_requested = true;
  ControllerCycleOutput out = cycle.Update(in);
  EXPECT_TRUE(out.rearmed);
  EXPECT_FALSE(out.safe_stopped);
  EXPECT_EQ(*out.tau_Nm, out.state.tau_Nm);
  EXPECT_EQ(ControllerRearmReason(0.0275), "re-armed at t=0.027500 s");
  // A request while running is consumed and does nothing.
  in = Good(12);
  in.rearm_requested = true;
  out = cycle.Update(in);
  EXPECT_FALSE(out.rearmed);
}

TEST(ControllerCycle, AReArmRequestSeenOnARefusedSampleWaitsForTheNextAnswer) {
  ControllerCycle cycle(Config());
  for (std::uint64_t k = 1; k <= 3; ++k) cycle.Update(FarOff(k));
  ControllerCycleInput in = Good(4);
  in.joint.q_rad(0) = NAN;
  in.rearm_requested = true;
  EXPECT_FALSE(cycle.Update(in).rearmed);
  const ControllerCycleOutput out = cycle.Update(Good(5));
  EXPECT_TRUE(out.rearmed);
  EXPECT_FALSE(out.safe_stopped);
}

TEST(ControllerCycle, AStaleWrenchInWallModeIsAnEventAndADeadlineMiss) {
  const ControllerCycleConfig c = Config();
  ControllerCycle cycle(c);
  ControllerCycleInput in = Good(1);
  in.wrench_age_periods = 2.5;  // late but usable: a miss, not yet stale (8 periods)
  ControllerCycleOutput out = cycle.Update(in);
  EXPECT_EQ(out.deadline_missed, 1u);
  EXPECT_EQ(out.event, InputEvent::kNone);
  for (std::uint64_t k = 2; k <= 4; ++k) {
    in = Good(k);
    in.wrench_age_periods = 9.0;
    out = cycle.Update(in);
    EXPECT_EQ(out.event, InputEvent::kStaleInput);
    EXPECT_EQ(out.deadline_missed, 1u);
    ASSERT_TRUE(out.tau_Nm.has_value());  // stale is answered (the hold after the limit)
  }
  EXPECT_TRUE(out.stopped);
  EXPECT_EQ(out.stop_reason, InputEvent::kStaleInput);
  EXPECT_EQ(*out.tau_Nm, Hold(c, in));
  in = Good(5);
  in.setpoint_age_periods = 8.5;  // a stale setpoint alike, but no Wrench deadline miss
  out = cycle.Update(in);
  EXPECT_EQ(out.event, InputEvent::kStaleInput);
  EXPECT_EQ(out.deadline_missed, 0u);
}

TEST(ControllerCycle, AnOutOfRangeSensorReadingIsAnEvent) {
  ControllerCycle cycle(Config());
  ControllerCycleInput in = Good(1);
  in.force_in_range = false;
  const ControllerCycleOutput out = cycle.Update(in);
  EXPECT_EQ(out.event, InputEvent::kForceOutOfRange);
  EXPECT_TRUE(out.tau_Nm.has_value());
  EXPECT_TRUE(out.report_event);
}

TEST(ControllerCycle, ReportsOnlyTheFirstTwentyRejections) {
  ControllerCycleConfig c = Config();
  c.controller.guard.event_limit = 1000;
  ControllerCycle cycle(c);
  int reported = 0;
  for (std::uint64_t k = 1; k <= 30; ++k) {
    ControllerCycleInput in = Good(k);
    in.f_sensor_N(0) = NAN;
    const ControllerCycleOutput out = cycle.Update(in);
    EXPECT_EQ(out.samples_rejected, 1u);
    reported += out.report_event ? 1 : 0;
  }
  EXPECT_EQ(reported, 20);
}

// joint_io silent (frozen, gone, its encoder stream lost): once answering, no JointState for more
// than max_age_periods + event_limit (the stale-input rule's bound) latches the safe stop; the
// next JointStates get the hold until a re-arm.
TEST(ControllerCycle, ASilentJointStateStreamLatchesTheSafeStop) {
  const ControllerCycleConfig c = Config();
  ControllerCycle cycle(c);
  const double limit = c.controller.guard.max_age_periods + c.controller.guard.event_limit;
  EXPECT_FALSE(cycle.CheckJointStateSilence(limit + 5));  // not answering yet: start-up
  ASSERT_TRUE(cycle.Update(Good(0)).tau_Nm.has_value());
  EXPECT_FALSE(cycle.CheckJointStateSilence(limit));  // at the bound: not yet
  EXPECT_FALSE(cycle.safe_stopped());
  EXPECT_TRUE(cycle.CheckJointStateSilence(limit + 0.1));
  EXPECT_TRUE(cycle.safe_stopped());
  EXPECT_FALSE(cycle.CheckJointStateSilence(limit + 10));    // entered once
  const ControllerCycleOutput held = cycle.Update(Good(1));  // joint_io back
  ASSERT_TRUE(held.tau_Nm.has_value());
  EXPECT_TRUE(held.safe_stopped);
  EXPECT_EQ(*held.tau_Nm, Hold(c, Good(1)));
  ControllerCycleInput rearm = Good(2);
  rearm.rearm_requested = true;
  EXPECT_TRUE(cycle.Update(rearm).rearmed);
}

}  // namespace
}  // namespace imp
