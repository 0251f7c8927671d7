// Kinematics and dynamics of the two-link arm checked against finite differences and identities.

#include "imp/arm_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "imp/error.h"

namespace imp {
namespace {

const TwoLinkParameters kArm;

// Samples q over the workspace, including near the straight-arm singularity q2 = 0.
template <typename F>
void ForEachConfiguration(F f) {
  for (double q1 = -3.0; q1 <= 3.0; q1 += 0.5) {
    for (double q2 = -3.0; q2 <= 3.0; q2 += 0.5) f(Vec2(q1, q2));
  }
}

TEST(ArmModel, PaperEndPointsMatchTheirJointAngles) {
  constexpr double kDeg = M_PI / 180.0;
  const Vec2 start = ForwardKinematics(kArm, Vec2(5 * kDeg, -5 * kDeg));
  const Vec2 end = ForwardKinematics(kArm, Vec2(115 * kDeg, -28 * kDeg));
  EXPECT_NEAR(start(0), 0.0392, 5e-4);
  EXPECT_NEAR(start(1), -1.1283, 5e-4);
  EXPECT_NEAR(end(0), 1.0869, 5e-4);
  EXPECT_NEAR(end(1), 0.1545, 5e-4);
}

TEST(ArmModel, JacobianMatchesFiniteDifferencesOfKinematics) {
  const double d = 1e-6;
  ForEachConfiguration([&](const Vec2& q) {
    Mat2 numeric;
    for (int j = 0; j < 2; ++j) {
      const Vec2 dq = Vec2::Unit(j) * d;
      numeric.col(j) =
          (ForwardKinematics(kArm, q + dq) - ForwardKinematics(kArm, q - dq)) / (2 * d);
    }
    EXPECT_LT((Jacobian(kArm, q) - numeric).cwiseAbs().maxCoeff(), 1e-8) << q.transpose();
  });
}

TEST(ArmModel, JacobianDotMatchesFiniteDifferencesOfJacobian) {
  const double dt = 1e-6;
  const Vec2 qd(0.7, -1.3);
  ForEachConfiguration([&](const Vec2& q) {
    const Mat2 numeric = (Jacobian(kArm, q + qd * dt) - Jacobian(kArm, q - qd * dt)) / (2 * dt);
    EXPECT_LT((JacobianDot(kArm, q, qd) - numeric).cwiseAbs().maxCoeff(), 1e-8);
  });
}

TEST(ArmModel, InertiaIsSymmetricPositiveDefinite) {
  ForEachConfiguration([&](const Vec2& q) {
    const Mat2 M = Inertia(kArm, q);
    EXPECT_EQ(M(0, 1), M(1, 0));
    const Eigen::SelfAdjointEigenSolver<Mat2> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.05) << q.transpose();
  });
}

TEST(ArmModel, MdotMinusTwoCIsSkewSymmetric) {
  const double dt = 1e-6;
  const Vec2 x(0.3, -0.8);
  ForEachConfiguration([&](const Vec2& q) {
    const Vec2 qd(1.1, -0.6);
    const Mat2 Mdot = (Inertia(kArm, q + qd * dt) - Inertia(kArm, q - qd * dt)) / (2 * dt);
    const Mat2 N = Mdot - 2.0 * Coriolis(kArm, q, qd);
    EXPECT_NEAR(x.dot(N * x), 0.0, 1e-8);
    EXPECT_LT((N + N.transpose()).cwiseAbs().maxCoeff(), 1e-8);
  });
}

TEST(ArmModel, GravityIsTheGradientOfPotentialEnergy) {
  const double d = 1e-6;
  ForEachConfiguration([&](const Vec2& q) {
    Vec2 numeric;
    for (int j = 0; j < 2; ++j) {
      const Vec2 dq = Vec2::Unit(j) * d;
      numeric(j) = (MechanicalEnergy(kArm, q + dq, Vec2::Zero()) -
                    MechanicalEnergy(kArm, q - dq, Vec2::Zero())) /
                   (2 * d);
    }
    EXPECT_LT((Gravity(kArm, q) - numeric).cwiseAbs().maxCoeff(), 1e-6);
  });
}

TEST(ArmModel, FrictionIsViscousPlusSmoothCoulomb) {
  const Vec2 f = Friction(kArm, Vec2(1.0, -1.0));  // far above ε: tanh = ±1
  EXPECT_NEAR(f(0), kArm.fv_Nms_rad(0) + kArm.fc_Nm(0), 1e-9);
  EXPECT_NEAR(f(1), -kArm.fv_Nms_rad(1) - kArm.fc_Nm(1), 1e-9);
  EXPECT_EQ(Friction(kArm, Vec2::Zero()), Vec2::Zero());
}

TEST(ArmModel, TipPayloadKeepsMassAndFirstMomentConsistent) {
  const TwoLinkParameters p = WithTipPayload(kArm, 0.5);
  EXPECT_DOUBLE_EQ(p.m2_kg, kArm.m2_kg + 0.5);
  EXPECT_NEAR(p.m2_kg * p.lc2_m, kArm.m2_kg * kArm.lc2_m + 0.5 * kArm.l2_m, 1e-12);
  // Inertia about the elbow grows by exactly m·l2².
  const double about_elbow_before = kArm.I2_kgm2 + kArm.m2_kg * kArm.lc2_m * kArm.lc2_m;
  const double about_elbow_after = p.I2_kgm2 + p.m2_kg * p.lc2_m * p.lc2_m;
  EXPECT_NEAR(about_elbow_after - about_elbow_before, 0.5 * kArm.l2_m * kArm.l2_m, 1e-12);
}

TEST(ArmModel, ComputeArmTermsAgreesWithTheFreeFunctions) {
  const Vec2 q(0.4, -0.9), qd(0.2, 0.5);
  ArmTerms t;
  ComputeArmTerms(kArm, q, qd, &t);
  EXPECT_EQ(t.x, ForwardKinematics(kArm, q));
  EXPECT_EQ(t.xd, Jacobian(kArm, q) * qd);
  EXPECT_EQ(t.Jdot_qd, JacobianDot(kArm, q, qd) * qd);
  EXPECT_EQ(t.C_qd, Coriolis(kArm, q, qd) * qd);
}

TEST(ArmModel, ValidationRefusesNonPhysicalParameters) {
  TwoLinkParameters p = kArm;
  p.m2_kg = -1.0;
  EXPECT_THROW(ValidateParameters(p, "robot"), Error);
}

}  // namespace
}  // namespace imp
