// The per-process step functions: joint I/O, force sensor, trajectory generator, controller.

#include <gtest/gtest.h>

#include <cmath>

#include "force_sensor/force_sensor.h"
#include "imp/error.h"
#include "impedance_controller/impedance_controller.h"
#include "joint_io/joint_io.h"
#include "trajectory_generator/trajectory_generator.h"

namespace imp {
namespace {

TEST(JointIo, DifferentiatesPositionWhenTheDeviceHasNoVelocity) {
  JointIo io(JointIoConfig{});
  EXPECT_EQ(io.Read(0.0, {Vec2(0.1, 0.2), std::nullopt}).qd_rad_s, Vec2::Zero());
  const JointSample s = io.Read(0.0025, {Vec2(0.1025, 0.195), std::nullopt});
  EXPECT_NEAR(s.qd_rad_s(0), 1.0, 1e-9);
  EXPECT_NEAR(s.qd_rad_s(1), -2.0, 1e-9);
  EXPECT_EQ(io.Read(0.005, {Vec2(0, 0), Vec2(3, 4)}).qd_rad_s, Vec2(3, 4));  // device velocity wins
}

TEST(JointIo, FiltersTheDifferencedVelocityWhenAsked) {
  JointIoConfig c;
  c.velocity_cutoff_hz = 20;
  JointIo io(c);
  io.Read(0, {Vec2::Zero(), std::nullopt});
  const JointSample s = io.Read(c.h_s, {Vec2(0.0025, 0), std::nullopt});  // raw difference = 1
  const double alpha = c.h_s / (c.h_s + 1 / (2 * M_PI * 20));
  EXPECT_NEAR(s.qd_rad_s(0), alpha, 1e-12);
}

TEST(JointIo, SaturatesAtTable1AndIgnoresNonFiniteCommands) {
  JointIoConfig c;
  c.safety.max_torque_rate_Nm_s = Vec2(1e9, 1e9);  // saturation alone (rate: its own test)
  JointIo io(c);
  EXPECT_EQ(io.Write(Vec2(500, -40)), Vec2(150, -15));
  EXPECT_EQ(io.Write(Vec2(20, 3)), Vec2(20, 3));
  EXPECT_EQ(io.Write(Vec2(NAN, 1)), Vec2(20, 3));  // keeps the last valid torque
  EXPECT_EQ(io.Write(Vec2(INFINITY, 1)), Vec2(20, 3));
}

TEST(ForceSensor, RemovesTheStartUpBiasAndChecksRange) {
  ForceSensorConfig c;
  c.bias_samples = 4;
  ForceSensorProcessor p(c);
  Vec6 offset;
  offset << 1, -2, 3, 0.1, 0.2, 0.3;
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(p.Update(offset).bias_ready && i < 3);
  Vec6 contact = offset;
  contact(0) += 10.0;
  const WrenchSample s = p.Update(contact);
  EXPECT_TRUE(s.bias_ready);
  EXPECT_NEAR(s.planar_force_N()(0), 10.0, 1e-12);
  EXPECT_NEAR(s.planar_force_N()(1), 0.0, 1e-12);
  EXPECT_TRUE(s.in_range);
  Vec6 over = Vec6::Zero();
  over(0) = 131.0;  // Table 2: ±130 N
  EXPECT_FALSE(p.Update(over).in_range);
  over(0) = NAN;
  EXPECT_FALSE(p.Update(over).in_range);
}

TEST(TrajectoryGenerator, StartsAtThePapersFirstPoint) {
  const CubicSegment s{0, 10, Vec2(5, -5) * M_PI / 180, Vec2(115, -28) * M_PI / 180};
  const TrajectoryGenerator gen(TwoLinkParameters{}, JointTrajectory({s}));
  const TaskReference r = gen.Update(0.0);
  EXPECT_NEAR(r.x_d_m(0), 0.0392, 5e-4);
  EXPECT_NEAR(r.x_d_m(1), -1.1283, 5e-4);
  EXPECT_EQ(r.xd_d_m_s, Vec2::Zero());
}

TEST(ImpedanceController, RotatesTheSensorForceIntoTheBaseFrame) {
  ControllerConfig c;
  const TwoLinkParameters arm;
  ImpedanceController sensor_frame(arm, c);
  c.force_in_sensor_frame = false;
  ImpedanceController base_frame(arm, c);
  ControllerInput in;
  in.joint.q_rad = Vec2(1.2, -0.3);
  in.setpoint.x_d_m = ForwardKinematics(arm, in.joint.q_rad);
  in.setpoint.xd_d_m_s = in.setpoint.xdd_d_m_s2 = Vec2::Zero();
  const Vec2 f_base(5.0, 1.0);
  in.f_sensor_N = ToolRotation(in.joint.q_rad).transpose() * f_base;
  const ControllerOutput a = sensor_frame.Update(in);
  in.f_sensor_N = f_base;
  const ControllerOutput b = base_frame.Update(in);
  EXPECT_LT((a.f_e_N - f_base).norm(), 1e-12);
  EXPECT_LT((a.tau_Nm - b.tau_Nm).norm(), 1e-9);
}

TEST(ImpedanceController, AtRestOnThePathCommandsGravityAndFrictionOnly) {
  const TwoLinkParameters arm;
  ImpedanceController ctl(arm, ControllerConfig{});
  ControllerInput in;
  in.joint.q_rad = Vec2(0.5, -0.2);
  in.setpoint.x_d_m = ForwardKinematics(arm, in.joint.q_rad);
  in.setpoint.xd_d_m_s = in.setpoint.xdd_d_m_s2 = Vec2::Zero();
  const ControllerOutput out = ctl.Update(in);
  EXPECT_LT((out.tau_Nm - Gravity(arm, in.joint.q_rad)).norm(), 1e-9);
  EXPECT_NEAR(out.V, 0.0, 1e-20);
  EXPECT_LT(out.error.xi.norm(), 1e-12);
}

TEST(ImpedanceController, RefusesGainsThatBreakTheTheorem) {
  ControllerConfig c;
  c.gains.Kv = c.gains.Md;
  EXPECT_THROW(ImpedanceController(TwoLinkParameters{}, c), Error);
}

}  // namespace
}  // namespace imp
