// Inverse dynamics (14): with an exact model the closed loop is ẍ = a (16); the pseudo-inverse
// (15) and the damped behaviour at a singular Jacobian.

#include "imp/inverse_dynamics.h"

#include <gtest/gtest.h>

#include "imp/contact.h"

namespace imp {
namespace {

const TwoLinkParameters kArm;

TEST(InverseDynamics, ExactModelGivesCommandedTaskAcceleration) {
  const SingularityPolicy policy;
  for (const Vec2& q : {Vec2(0.3, -0.4), Vec2(1.5, -0.9), Vec2(2.0, 0.7)}) {
    const Vec2 qd(0.4, -0.3), a(1.2, -0.7), f_e(5.0, -2.0);
    ArmTerms t;
    ComputeArmTerms(kArm, q, qd, &t);
    const TorqueResult r = InverseDynamicsTorque(t, a, f_e, policy);
    ASSERT_FALSE(r.near_singular);
    // Plant (5): M q̈ = τ − C q̇ − g − f_r − Jᵀ f_e, then ẍ = J q̈ + J̇ q̇ (3).
    const Vec2 qdd = t.M.inverse() * (r.tau_Nm - t.C_qd - t.g - t.f_r - t.J.transpose() * f_e);
    EXPECT_LT((t.J * qdd + t.Jdot_qd - a).norm(), 1e-10) << q.transpose();
  }
}

TEST(InverseDynamics, RightPseudoInverseIsARightInverse) {
  Eigen::Matrix<double, 2, 3> J;
  J << 1.0, 0.5, -0.2, 0.3, 0.9, 0.4;
  const Eigen::Matrix<double, 3, 2> Jp = RightPseudoInverse<2, 3>(J);
  EXPECT_LT((J * Jp - Mat2::Identity()).norm(), 1e-12);
  const Mat2 J2 = J.leftCols<2>();
  EXPECT_LT((RightPseudoInverse<2, 2>(J2) - J2.inverse()).norm(), 1e-12);
}

TEST(InverseDynamics, StaysBoundedAndFlaggedThroughTheSingularity) {
  const SingularityPolicy policy;
  const Vec2 a(0.5, 0.5);
  for (double q2 = -0.05; q2 <= 0.05; q2 += 0.0005) {  // through the straight arm, q2 = 0
    ArmTerms t;
    ComputeArmTerms(kArm, Vec2(0.6, q2), Vec2::Zero(), &t);
    const TorqueResult r = InverseDynamicsTorque(t, a, Vec2::Zero(), policy);
    ASSERT_TRUE(r.tau_Nm.allFinite()) << q2;
    EXPECT_EQ(r.near_singular, r.sigma_min < policy.sigma_threshold_m);
    if (std::abs(q2) < 1e-9) {
      EXPECT_TRUE(r.near_singular);
    }
    // The damped inverse never amplifies more than 1/ε, singular or not.
    double s = 0;
    const Mat2 Jinv = DampedInverse(t.J, policy, &s);
    const double gain = Eigen::JacobiSVD<Mat2>(Jinv).singularValues()(0);
    EXPECT_LE(gain, 1.0 / policy.sigma_threshold_m * (1 + 1e-9)) << q2;
    const double bound = t.M.norm() * a.norm() * gain + t.g.norm();
    EXPECT_LE(r.tau_Nm.norm(), bound * (1 + 1e-9));
  }
}

TEST(InverseDynamics, DampedInverseIsContinuousAtTheThreshold) {
  const SingularityPolicy policy;
  Mat2 J;
  J << 1.0, 0.0, 0.0, policy.sigma_threshold_m;  // σ_min exactly at the threshold
  double s = 0;
  const Mat2 at = DampedInverse(J, policy, &s);
  J(1, 1) *= (1 - 1e-9);
  const Mat2 below = DampedInverse(J, policy, &s);
  EXPECT_LT((at - below).norm() / at.norm(), 1e-6);
}

TEST(Contact, SpringOnlyWhenPenetratingAndNeverPulling) {
  Wall w;
  w.b_e_Ns_m = 100;
  w.mu = 0.3;
  EXPECT_EQ(ContactForce(w, Vec2(0.97, 0.0), Vec2(1, 1)), Vec2::Zero());
  const Vec2 f = ContactForce(w, Vec2(0.981, 0.0), Vec2(0, 0));
  EXPECT_NEAR(f(0), 10.0, 1e-9);  // k_e δ (6)
  const Vec2 leaving = ContactForce(w, Vec2(0.981, 0.0), Vec2(-1.0, 0.0));
  EXPECT_GE(leaving(0), 0.0);  // damping cannot make the wall pull
  const Vec2 sliding = ContactForce(w, Vec2(0.981, 0.0), Vec2(0.0, 0.5));
  EXPECT_NEAR(sliding(1), 0.3 * sliding(0), 1e-6);  // along the motion, μ f_n
}

}  // namespace
}  // namespace imp
