// The plant: energy conservation of the integrator, actuator limits and sensor models.

#include "plant/plant.h"

#include <gtest/gtest.h>

#include <cmath>

namespace imp {
namespace {

PlantConfig FrictionlessFreeArm() {
  PlantConfig c;
  c.arm.fv_Nms_rad.setZero();
  c.arm.fc_Nm.setZero();
  c.wall.point_m = Vec2(10.0, 0.0);  // out of reach
  return c;
}

TEST(Plant, ConservesEnergyWithoutFrictionOrTorque) {
  // A free double pendulum released from 60°/−30°: 10 s of chaotic swinging.
  Plant plant(FrictionlessFreeArm(), Vec2(M_PI / 3, -M_PI / 6), Vec2::Zero());
  const double E0 = plant.Energy();
  double max_drift = 0, max_kinetic = 0;
  for (int k = 0; k < 4000; ++k) {
    plant.Step(Vec2::Zero(), 0.0025);
    max_drift = std::max(max_drift, std::abs(plant.Energy() - E0));
    max_kinetic = std::max(
        max_kinetic, 0.5 * plant.qd().dot(Inertia(plant.config().arm, plant.q()) * plant.qd()));
  }
  EXPECT_GT(max_kinetic, 5.0);               // it really moved (joules)
  EXPECT_LT(max_drift, 1e-6 * max_kinetic);  // stated tolerance: 1 ppm of the energy in motion
}

TEST(Plant, HoldsStillUnderGravityCompensation) {
  PlantConfig c = FrictionlessFreeArm();
  const Vec2 q0(0.7, -0.4);
  Plant plant(c, q0, Vec2::Zero());
  for (int k = 0; k < 400; ++k) plant.Step(Gravity(c.arm, plant.q()), 0.0025);
  EXPECT_LT((plant.q() - q0).norm(), 1e-6);
}

TEST(Plant, SaturatesTorqueAtTheAmplifierLimits) {
  PlantConfig c = FrictionlessFreeArm();
  c.arm.g_m_s2 = 0.0;
  Plant a(c, Vec2::Zero(), Vec2::Zero()), b(c, Vec2::Zero(), Vec2::Zero());
  a.Step(Vec2(1e6, -1e6), 0.0025);
  b.Step(Vec2(150, -15), 0.0025);
  EXPECT_EQ(a.q(), b.q());
}

TEST(Plant, EncoderQuantisesToCounts) {
  PlantConfig c = FrictionlessFreeArm();
  c.encoder.counts_per_rev = 1024000;
  c.encoder.reports_velocity = false;
  const Vec2 q(0.123456789, -0.987654321);
  const JointReading r = Plant(c, q, Vec2::Zero()).ReadJoints();
  const double step = 2 * M_PI / 1024000;
  EXPECT_FALSE(r.qd_rad_s.has_value());
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(std::abs(r.q_rad(i) - q(i)), step);
    EXPECT_NEAR(r.q_rad(i) / step, std::round(r.q_rad(i) / step), 1e-6);
  }
}

TEST(Plant, ForceSensorReportsInTheToolFrameWithOffsetAndNoise) {
  PlantConfig c;
  c.ft.offset << 1, 2, 3, 0, 0, 0;
  c.ft.noise_std << 0.05, 0.05, 0, 0, 0, 0;
  c.wall.point_m = Vec2(0.5, 0.0);  // the arm at q below starts in contact
  const Vec2 q(1.2, -0.3);
  Plant plant(c, q, Vec2::Zero());
  const Vec2 f_base = plant.ContactForceNow();
  ASSERT_GT(f_base(0), 1.0);
  Vec2 mean = Vec2::Zero();
  const int n = 20000;
  for (int i = 0; i < n; ++i) mean += plant.ReadForceTorque().head<2>() / n;
  const Vec2 expected = ToolRotation(q).transpose() * f_base + Vec2(1, 2);
  EXPECT_LT((mean - expected).norm(), 0.005);  // 5σ/√n
}

TEST(Plant, SameSeedSameNoise) {
  PlantConfig c;
  c.ft.noise_std.setConstant(0.1);
  Plant a(c, Vec2::Zero(), Vec2::Zero()), b(c, Vec2::Zero(), Vec2::Zero());
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.ReadForceTorque(), b.ReadForceTorque());
}

}  // namespace
}  // namespace imp
