#include "imp/arm_model.h"

#include <cmath>
#include <string>

#include "imp/error.h"

namespace imp {

Vec2 ForwardKinematics(const TwoLinkParameters& p, const Vec2& q) {
  const double q12 = q(0) + q(1);
  return {p.l1_m * std::sin(q(0)) + p.l2_m * std::sin(q12),    // (27)
          -p.l1_m * std::cos(q(0)) - p.l2_m * std::cos(q12)};  // (28)
}

Mat2 Jacobian(const TwoLinkParameters& p, const Vec2& q) {
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
  const double s12 = std::sin(q(0) + q(1)), c12 = std::cos(q(0) + q(1));
  Mat2 J;
  J << p.l1_m * c1 + p.l2_m * c12, p.l2_m * c12,  //
      p.l1_m * s1 + p.l2_m * s12, p.l2_m * s12;
  return J;
}

Mat2 JacobianDot(const TwoLinkParameters& p, const Vec2& q, const Vec2& qd) {
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
  const double s12 = std::sin(q(0) + q(1)), c12 = std::cos(q(0) + q(1));
  const double w12 = qd(0) + qd(1);
  Mat2 Jd;
  Jd << -p.l1_m * s1 * qd(0) - p.l2_m * s12 * w12, -p.l2_m * s12 * w12,  //
      p.l1_m * c1 * qd(0) + p.l2_m * c12 * w12, p.l2_m * c12 * w12;
  return Jd;
}

Mat2 Inertia(const TwoLinkParameters& p, const Vec2& q) {
  const double c2 = std::cos(q(1));
  const double m2lc2sq = p.m2_kg * p.lc2_m * p.lc2_m;
  const double coupling = p.m2_kg * p.l1_m * p.lc2_m * c2;
  Mat2 M;
  M(0, 0) = p.m1_kg * p.lc1_m * p.lc1_m + p.m2_kg * p.l1_m * p.l1_m + m2lc2sq + 2.0 * coupling +
            p.I1_kgm2 + p.I2_kgm2;
  M(0, 1) = m2lc2sq + coupling + p.I2_kgm2;
  M(1, 0) = M(0, 1);
  M(1, 1) = m2lc2sq + p.I2_kgm2;
  return M;
}

Mat2 Coriolis(const TwoLinkParameters& p, const Vec2& q, const Vec2& qd) {
  // Christoffel form, so that Ṁ − 2C is skew-symmetric.
  const double h = p.m2_kg * p.l1_m * p.lc2_m * std::sin(q(1));
  Mat2 C;
  C << -h * qd(1), -h * (qd(0) + qd(1)),  //
      h * qd(0), 0.0;
  return C;
}

Vec2 Gravity(const TwoLinkParameters& p, const Vec2& q) {
  const double s1 = std::sin(q(0)), s12 = std::sin(q(0) + q(1));
  const double g2 = p.m2_kg * p.lc2_m * p.g_m_s2 * s12;
  return {(p.m1_kg * p.lc1_m + p.m2_kg * p.l1_m) * p.g_m_s2 * s1 + g2, g2};
}

Vec2 Friction(const TwoLinkParameters& p, const Vec2& qd) {
  const double eps = p.coulomb_epsilon_rad_s;
  return {p.fv_Nms_rad(0) * qd(0) + p.fc_Nm(0) * std::tanh(qd(0) / eps),
          p.fv_Nms_rad(1) * qd(1) + p.fc_Nm(1) * std::tanh(qd(1) / eps)};
}

Mat2 ToolRotation(const Vec2& q) {
  const double phi = q(0) + q(1);
  Mat2 R;
  R << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
  return R;
}

void ComputeArmTerms(const TwoLinkParameters& p, const Vec2& q, const Vec2& qd, ArmTerms* out) {
  out->x = ForwardKinematics(p, q);
  out->J = Jacobian(p, q);
  out->Jdot_qd = JacobianDot(p, q, qd) * qd;
  out->xd = out->J * qd;
  out->M = Inertia(p, q);
  out->C_qd = Coriolis(p, q, qd) * qd;
  out->g = Gravity(p, q);
  out->f_r = Friction(p, qd);
}

double MechanicalEnergy(const TwoLinkParameters& p, const Vec2& q, const Vec2& qd) {
  const double kinetic = 0.5 * qd.dot(Inertia(p, q) * qd);
  const double y1 = -p.lc1_m * std::cos(q(0));
  const double y2 = -p.l1_m * std::cos(q(0)) - p.lc2_m * std::cos(q(0) + q(1));
  return kinetic + p.g_m_s2 * (p.m1_kg * y1 + p.m2_kg * y2);
}

TwoLinkParameters WithTipPayload(const TwoLinkParameters& p, double payload_kg) {
  TwoLinkParameters out = p;
  const double m = p.m2_kg + payload_kg;
  const double lc = (p.m2_kg * p.lc2_m + payload_kg * p.l2_m) / m;
  out.m2_kg = m;
  out.lc2_m = lc;
  out.I2_kgm2 = p.I2_kgm2 + p.m2_kg * (p.lc2_m - lc) * (p.lc2_m - lc) +
                payload_kg * (p.l2_m - lc) * (p.l2_m - lc);  // parallel-axis theorem
  return out;
}

InvalidParameter FindInvalidParameter(const TwoLinkParameters& p) {
  const struct {
    const char* field;
    bool ok;
    const char* reason;
  } checks[] = {
      {"m1_kg", p.m1_kg > 0, "link masses must be positive"},
      {"m2_kg", p.m2_kg > 0, "link masses must be positive"},
      {"l1_m", p.l1_m > 0, "link lengths must be positive"},
      {"l2_m", p.l2_m > 0, "link lengths must be positive"},
      {"lc1_m", p.lc1_m >= 0, "centre-of-mass distances must be >= 0"},
      {"lc2_m", p.lc2_m >= 0, "centre-of-mass distances must be >= 0"},
      {"I1_kgm2", p.I1_kgm2 > 0, "link inertias must be positive"},
      {"I2_kgm2", p.I2_kgm2 > 0, "link inertias must be positive"},
      {"g_m_s2", p.g_m_s2 >= 0, "gravity must be >= 0"},
      {"fv_Nms_rad", (p.fv_Nms_rad.array() >= 0).all(), "friction coefficients must be >= 0"},
      {"fc_Nm", (p.fc_Nm.array() >= 0).all(), "friction coefficients must be >= 0"},
      {"coulomb_epsilon_rad_s", p.coulomb_epsilon_rad_s > 0, "must be positive"},
  };
  for (const auto& c : checks) {
    if (!c.ok) return {c.field, c.reason};
  }
  return {};
}

void ValidateParameters(const TwoLinkParameters& p, const char* where) {
  const InvalidParameter bad = FindInvalidParameter(p);
  if (bad.field != nullptr) {
    throw Error(std::string(where) + ": " + bad.field + ": " + bad.reason);
  }
}

}  // namespace imp
