// Cubic joint trajectory (26) and its exact task-space derivatives (27–28, 2–3).

#include "imp/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "imp/error.h"

namespace imp {
namespace {

constexpr double kDeg = M_PI / 180.0;
const TwoLinkParameters kArm;
const CubicSegment kPaper{0.0, 10.0, Vec2(5, -5) * kDeg, Vec2(115, -28) * kDeg};

TEST(Trajectory, CubicHitsEndPointsWithZeroVelocity) {
  const JointReference a = EvaluateCubic(kPaper, 0.0);
  const JointReference b = EvaluateCubic(kPaper, 10.0 - 1e-12);
  EXPECT_LT((a.q_rad - kPaper.q0_rad).norm(), 1e-15);
  EXPECT_LT((b.q_rad - kPaper.qf_rad).norm(), 1e-9);
  EXPECT_LT(a.qd_rad_s.norm(), 1e-15);
  EXPECT_LT(b.qd_rad_s.norm(), 1e-9);
  const JointReference mid = EvaluateCubic(kPaper, 5.0);
  EXPECT_LT((mid.q_rad - 0.5 * (kPaper.q0_rad + kPaper.qf_rad)).norm(), 1e-12);
  EXPECT_LT((mid.qd_rad_s - 1.5 * (kPaper.qf_rad - kPaper.q0_rad) / 10.0).norm(), 1e-12);
}

TEST(Trajectory, TaskDerivativesMatchFiniteDifferences) {
  const JointTrajectory traj({kPaper});
  const double dt = 1e-5;
  for (double t = 0.5; t < 9.6; t += 0.75) {
    const TaskReference x = ToTaskSpace(kArm, traj.Evaluate(t), t);
    const TaskReference xp = ToTaskSpace(kArm, traj.Evaluate(t + dt), t + dt);
    const TaskReference xm = ToTaskSpace(kArm, traj.Evaluate(t - dt), t - dt);
    EXPECT_LT((x.xd_d_m_s - (xp.x_d_m - xm.x_d_m) / (2 * dt)).norm(), 1e-8) << t;
    EXPECT_LT((x.xdd_d_m_s2 - (xp.xd_d_m_s - xm.xd_d_m_s) / (2 * dt)).norm(), 1e-7) << t;
  }
}

TEST(Trajectory, HoldsStartBeforeAndEndAfter) {
  const JointTrajectory traj({kPaper});
  EXPECT_EQ(traj.Evaluate(-1.0).q_rad, kPaper.q0_rad);
  const JointReference after = traj.Evaluate(12.0);
  EXPECT_LT((after.q_rad - kPaper.qf_rad).norm(), 1e-15);
  EXPECT_EQ(after.qd_rad_s, Vec2::Zero());
  EXPECT_EQ(after.qdd_rad_s2, Vec2::Zero());
}

TEST(Trajectory, SegmentsChainContinuously) {
  const CubicSegment back{10.0, 15.0, kPaper.qf_rad, kPaper.q0_rad};
  const JointTrajectory traj({kPaper, back});
  EXPECT_LT((traj.Evaluate(10.0).q_rad - kPaper.qf_rad).norm(), 1e-12);
  EXPECT_LT((traj.Evaluate(15.0).q_rad - kPaper.q0_rad).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(traj.end_time_s(), 15.0);
}

TEST(Trajectory, RefusesGapsAndEmptyLists) {
  EXPECT_THROW(JointTrajectory({}), Error);
  const CubicSegment jump{10.0, 15.0, Vec2(0, 0), Vec2(1, 1)};
  EXPECT_THROW(JointTrajectory({kPaper, jump}), Error);
  const CubicSegment late{11.0, 15.0, kPaper.qf_rad, kPaper.q0_rad};
  EXPECT_THROW(JointTrajectory({kPaper, late}), Error);
  EXPECT_THROW(JointTrajectory({CubicSegment{1.0, 1.0, Vec2::Zero(), Vec2::Zero()}}), Error);
}

}  // namespace
}  // namespace imp
