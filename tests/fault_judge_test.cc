// The fault judge case by case, on constructed observations: who held the arm and when, the
// drop from the fault until the re-arm, the torques, the re-arm and the tracking after it.

#include "run/fault_judge.h"

#include <gtest/gtest.h>

namespace imp::tools {
namespace {

msg::PlantTruth Truth(double t_s, double y_m, double tau1 = 0, double tau2 = 0) {
  msg::PlantTruth p;
  p.t_s = t_s;
  p.x_m = {0.4, y_m};
  p.tau_Nm = {tau1, tau2};
  return p;
}

msg::Diagnostics Report(const std::string& component, int mode, const std::string& reason) {
  msg::Diagnostics d;
  d.component = component;
  d.mode = static_cast<msg::Mode>(mode);
  d.reason = reason;
  return d;
}

// `component` reported `reason` (its latest) and, if it is one, its first safe stop.
void Saw(Observations& seen, const std::string& component, int mode, const std::string& reason) {
  seen.diagnostics[component] = Report(component, mode, reason);
  if (reason.rfind("safe stop at t=", 0) == 0) seen.first_safe_stop.emplace(component, reason);
}

FaultRecord FaultAt(double t_s) {
  FaultRecord f;
  f.fault_t_s = t_s;
  f.fault_log_ns = 1;
  return f;
}

TEST(FaultJudge, NothingReceivedAndNoFault) {
  const FaultVerdict v = JudgeFault(Observations{}, FaultRecord{});
  EXPECT_EQ(v.joint_io_mode, -1);
  EXPECT_EQ(v.controller_mode, -1);
  EXPECT_EQ(v.joint_io_reason, "");
  EXPECT_EQ(v.safe_by, "");
  EXPECT_EQ(v.drop_m, 0.0);
  EXPECT_EQ(v.tau_max_Nm[0], 0.0);
  EXPECT_FALSE(v.fault);
  EXPECT_EQ(v.safe_after_s, -1.0);
  EXPECT_EQ(v.joint_io_rearmed_at_s, -1.0);
  EXPECT_EQ(v.xi_max_after_rearm_m, -1.0);
}

TEST(FaultJudge, NoFaultNoSafeStopMeasuresNoDropButTheTorquesOfTheWholeRun) {
  Observations seen;
  seen.truth = {Truth(0.0, 0.5, 10, -2), Truth(1.0, 0.3, -40, 1), Truth(2.0, 0.1, 5, 3)};
  Saw(seen, "joint_io", 2, "running");
  const FaultVerdict v = JudgeFault(seen, FaultRecord{});
  EXPECT_EQ(v.joint_io_mode, 2);
  EXPECT_EQ(v.joint_io_reason, "running");
  EXPECT_EQ(v.drop_m, 0.0);  // the task's own motion is no drop
  EXPECT_EQ(v.tau_max_Nm[0], 40.0);
  EXPECT_EQ(v.tau_max_Nm[1], 3.0);
}

TEST(FaultJudge, HeldByJointIoAfterTheFault) {
  Observations seen;
  Saw(seen, "joint_io", 3, "safe stop at t=3.0075 s (cycle 1203): commands missed their deadline");
  Saw(seen, "impedance_controller", 2, "running");
  seen.truth = {Truth(2.9, 0.60), Truth(3.0, 0.50), Truth(3.01, 0.495), Truth(3.02, 0.497)};
  const FaultVerdict v = JudgeFault(seen, FaultAt(3.0));
  EXPECT_TRUE(v.fault);
  EXPECT_EQ(v.safe_by, "joint_io");
  EXPECT_NEAR(v.safe_after_s, 0.0075, 1e-12);
  EXPECT_NEAR(v.drop_m, 0.005, 1e-12);  // from y at the fault, not from before it
  EXPECT_EQ(v.fault_at_s, 3.0);
}

TEST(FaultJudge, TheControllerHoldingFirstIsTheSafeReaction) {
  Observations seen;
  Saw(seen, "impedance_controller", 3,
      "safe stop at t=7.020000 s: stale Wrench or CartesianSetpoint");
  Saw(seen, "joint_io", 3, "safe stop at t=7.0400 s (cycle 2816): commands missed their deadline");
  const FaultVerdict v = JudgeFault(seen, FaultAt(7.0));
  EXPECT_EQ(v.safe_by, "impedance_controller");
  EXPECT_NEAR(v.safe_after_s, 0.02, 1e-12);
  EXPECT_EQ(v.controller_mode, 3);
}

TEST(FaultJudge, ASimultaneousHoldIsJointIos) {
  Observations seen;
  Saw(seen, "impedance_controller", 3, "safe stop at t=5.0000 s: x");
  Saw(seen, "joint_io", 3, "safe stop at t=5.0000 s: y");
  EXPECT_EQ(JudgeFault(seen, FaultAt(4.99)).safe_by, "joint_io");
}

// The plant's amplifiers braking on their command watchdog are a safe reaction too (joint_io
// frozen: nobody else can act on the arm).
TEST(FaultJudge, ThePlantsAmplifierWatchdogCanBeTheFirstSafeReaction) {
  Observations seen;
  const std::string braked =
      "safe stop at t=3.0400 s: amplifier command watchdog (no torque command for 40 ms)";
  Saw(seen, "plant", 3, braked);
  Saw(seen, "impedance_controller", 3, "safe stop at t=3.0500 s: JointState missing");
  const FaultVerdict v = JudgeFault(seen, FaultAt(3.0));
  EXPECT_EQ(v.safe_by, "plant");
  EXPECT_NEAR(v.safe_after_s, 0.04, 1e-12);
  EXPECT_EQ(v.plant_mode, 3);
  EXPECT_EQ(v.plant_reason, braked);
  Saw(seen, "joint_io", 3, "safe stop at t=3.0400 s (cycle 1216): y");  // a tie: joint_io's
  EXPECT_EQ(JudgeFault(seen, FaultAt(3.0)).safe_by, "joint_io");
}

TEST(FaultJudge, TheFirstSafeStopCountsNotTheLatestReason) {
  Observations seen;
  Saw(seen, "joint_io", 3, "safe stop at t=3.0100 s: first");
  Saw(seen, "joint_io", 3, "safe stop at t=3.5000 s: second");
  Saw(seen, "joint_io", 2, "re-armed at t=4.2500 s (cycle 1700)");
  const FaultVerdict v = JudgeFault(seen, FaultAt(3.0));
  EXPECT_NEAR(v.safe_after_s, 0.01, 1e-12);
  EXPECT_EQ(v.joint_io_reason, "re-armed at t=4.2500 s (cycle 1700)");
  EXPECT_EQ(v.joint_io_rearmed_at_s, 4.25);
}

TEST(FaultJudge, AProcessThatNeverHeldHasNoSafeReaction) {
  Observations seen;
  Saw(seen, "joint_io", 2, "running");
  seen.truth = {Truth(3.0, 0.5), Truth(3.1, 0.4)};
  const FaultVerdict v = JudgeFault(seen, FaultAt(3.0));
  EXPECT_EQ(v.safe_by, "");
  EXPECT_EQ(v.safe_after_s, -1.0);
  EXPECT_NEAR(v.drop_m, 0.1, 1e-12);  // the arm fell and nobody held it
}

TEST(FaultJudge, ASafeStopBeforeTheFaultIsReportedAsNegative) {
  Observations seen;
  Saw(seen, "joint_io", 3, "safe stop at t=2.5000 s: commands missed their deadline");
  const FaultVerdict v = JudgeFault(seen, FaultAt(3.0));
  EXPECT_EQ(v.safe_by, "joint_io");
  EXPECT_NEAR(v.safe_after_s, -0.5, 1e-12);  // not a reaction to the fault: tests refuse it
}

TEST(FaultJudge, WithoutAFaultTheDropCountsFromTheFirstSafeStop) {
  Observations seen;
  Saw(seen, "joint_io", 3, "safe stop at t=1.0000 s: rogue");
  seen.truth = {Truth(0.5, 0.9), Truth(1.0, 0.5), Truth(1.5, 0.48)};
  const FaultVerdict v = JudgeFault(seen, FaultRecord{});
  EXPECT_FALSE(v.fault);
  EXPECT_NEAR(v.drop_m, 0.02, 1e-12);
  EXPECT_EQ(v.safe_after_s, -1.0);
}

TEST(FaultJudge, AMalformedSafeStopTimeIsNoSafeStop) {
  Observations seen;
  Saw(seen, "joint_io", 3, "safe stop at t=soon");
  Saw(seen, "impedance_controller", 2, "re-armed at t=x");
  const FaultVerdict v = JudgeFault(seen, FaultAt(1.0));
  EXPECT_EQ(v.safe_by, "");
  EXPECT_EQ(v.safe_after_s, -1.0);
  EXPECT_EQ(v.joint_io_rearmed_at_s, -1.0);  // the controller's re-arm is not joint_io's
}

TEST(FaultJudge, TheDropEndsAtTheRearmAndTrackingIsJudgedOnceSettled) {
  Observations seen;
  seen.truth = {Truth(1.5, 0.5), Truth(2.0, 0.49), Truth(2.6, 0.2)};  // after the re-arm: the task
  for (double t : {2.6, 3.9, 4.0, 4.5}) {
    msg::ControllerState s;
    s.t_s = t;
    s.xi_m = {t == 2.6 ? 0.3 : 0.003, t == 4.5 ? 0.004 : 0.0};
    seen.states.push_back(s);
  }
  Saw(seen, "joint_io", 2, "re-armed at t=2.5025 s (cycle 1001)");
  FaultRecord f = FaultAt(1.5);
  f.rearm_t_s = 2.5;
  f.joint_io_mode_before_rearm = 3;
  f.controller_mode_before_rearm = 2;
  f.fault_window_s = 0.03;
  const FaultVerdict v = JudgeFault(seen, f);
  EXPECT_NEAR(v.drop_m, 0.01, 1e-12);
  EXPECT_EQ(v.rearm_at_s, 2.5);
  EXPECT_EQ(v.joint_io_mode_before_rearm, 3);
  EXPECT_EQ(v.controller_mode_before_rearm, 2);
  EXPECT_EQ(v.fault_window_s, 0.03);
  EXPECT_EQ(v.joint_io_rearmed_at_s, 2.5025);
  EXPECT_NEAR(v.xi_max_after_rearm_m, 0.005, 1e-12);  // from t = 4.0 on: not the 0.3 at 2.6
}

TEST(FaultJudge, NoStateSettledAfterTheRearmLeavesTrackingUnjudged) {
  Observations seen;
  msg::ControllerState s;
  s.t_s = 3.0;
  seen.states.push_back(s);
  FaultRecord f = FaultAt(1.0);
  f.rearm_t_s = 2.5;
  EXPECT_EQ(JudgeFault(seen, f).xi_max_after_rearm_m, -1.0);
}

}  // namespace
}  // namespace imp::tools
