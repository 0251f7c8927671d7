#include "plant/plant.h"

#include <Eigen/Dense>
#include <cmath>

#include "imp/error.h"

namespace imp {

Plant::Plant(const PlantConfig& config, const Vec2& q0_rad, const Vec2& qd0_rad_s)
    : config_(config), q_(q0_rad), qd_(qd0_rad_s), rng_(config.ft.seed) {
  ValidateParameters(config.arm, "plant.arm");
  ValidateWall(config.wall, "plant.wall");
  ThrowUnless(config.substeps >= 1, "plant.substeps must be >= 1");
  ThrowUnless(config.encoder.counts_per_rev >= 0, "plant.encoder.counts_per_rev must be >= 0");
}

void Plant::Derivative(const Vec2& q, const Vec2& qd, const Vec2& tau, Vec2* qdd) const {
  const TwoLinkParameters& p = config_.arm;
  const Mat2 J = Jacobian(p, q);
  const Vec2 f_e = ContactForce(config_.wall, ForwardKinematics(p, q), J * qd);
  const Vec2 rhs =
      tau - Coriolis(p, q, qd) * qd - Gravity(p, q) - Friction(p, qd) - J.transpose() * f_e;  // (5)
  *qdd = Inertia(p, q).ldlt().solve(rhs);
}

void Plant::Step(const Vec2& tau_Nm, double h_s) {
  const Vec2 tau = tau_Nm.cwiseMax(-config_.tau_limit_Nm).cwiseMin(config_.tau_limit_Nm);
  const double dt = h_s / config_.substeps;
  for (int i = 0; i < config_.substeps; ++i) {  // classical RK4 on (q, q̇)
    Vec2 a1, a2, a3, a4;
    Derivative(q_, qd_, tau, &a1);
    const Vec2 v1 = qd_;
    const Vec2 v2 = qd_ + 0.5 * dt * a1;
    Derivative(q_ + 0.5 * dt * v1, v2, tau, &a2);
    const Vec2 v3 = qd_ + 0.5 * dt * a2;
    Derivative(q_ + 0.5 * dt * v2, v3, tau, &a3);
    const Vec2 v4 = qd_ + dt * a3;
    Derivative(q_ + dt * v3, v4, tau, &a4);
    q_ += dt / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
    qd_ += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  }
  t_s_ += h_s;
}

JointReading Plant::ReadJoints() const {
  JointReading r;
  const double cpr = config_.encoder.counts_per_rev;
  if (cpr > 0) {
    const double step = 2.0 * M_PI / cpr;
    r.q_rad = (q_ / step).array().floor().matrix() * step;  // counts of an incremental encoder
  } else {
    r.q_rad = q_;
  }
  if (config_.encoder.reports_velocity) r.qd_rad_s = qd_;
  return r;
}

Vec2 Plant::ContactForceNow() const { return ContactForce(config_.wall, x(), xd()); }

Vec6 Plant::ReadForceTorque() {
  // The sensor frame turns with the tool by φ = q1 + q2; forces are expressed in it.
  Vec6 w = Vec6::Zero();
  w.head<2>() = ToolRotation(q_).transpose() * ContactForceNow();
  for (int i = 0; i < 6; ++i) {
    if (config_.ft.noise_std(i) > 0) w(i) += config_.ft.noise_std(i) * normal_(rng_);
  }
  return w + config_.ft.offset;
}

}  // namespace imp
