#include "imp/impedance_law.h"

#include "imp/config_node.h"
#include "imp/error.h"
#include "imp/potential_registry.h"

namespace imp {

Law MakeLaw(const std::string& name, const ConfigNode* params) {
  const LawEntry* entry = FindLaw(name);
  if (entry == nullptr) {
    throw Error("unknown control law '" + name + "' (expected " + LawNameList() + ")");
  }
  if (entry->make == nullptr && params != nullptr) {
    params->Fail("law '" + name + "' has no potential and takes no params");
  }
  Law law{entry->name, entry->label, entry->make ? entry->make(params) : nullptr, nullptr};
  law.monitored = law.potential ? law.potential : ParseLaw("pd").potential;
  return law;
}

Law ParseLaw(const std::string& name) { return MakeLaw(name, nullptr); }

double PotentialValue(const Law& law, const Mat2& Kp, const Vec2& xi) {
  return law.monitored->Value(Kp, xi);
}

Vec2 PotentialGradient(const Law& law, const Mat2& Kp, const Vec2& xi) {
  return law.monitored->Gradient(Kp, xi);
}

Vec2 DesignToolAcceleration(const Vec2& xdd_d, const Vec2& xdd_fe, const Vec2& grad_Up,
                            const Vec2& xi_dot, const Mat2& Md, const Mat2& Kv) {
  return xdd_d - xdd_fe + Md.inverse() * (grad_Up + Kv * xi_dot);  // (18)
}

Vec2 HoganAcceleration(const Vec2& xdd_d, const Vec2& x_tilde, const Vec2& xd_tilde,
                       const Vec2& f_e, const ImpedanceGains& g) {
  return xdd_d + g.Md.inverse() * (g.Kd * x_tilde + g.Bd * xd_tilde - f_e);  // (25)
}

Vec2 ControlAcceleration(const Law& law, const ImpedanceGains& g, const ImpedanceError& e,
                         const Vec2& xdd_d, const Vec2& xdd_fe, const Vec2& f_e) {
  if (!law.potential) return HoganAcceleration(xdd_d, e.x_tilde, e.xd_tilde, f_e, g);  // (25)
  return DesignToolAcceleration(xdd_d, xdd_fe, law.potential->Gradient(g.Kp, e.xi), e.xi_dot, g.Md,
                                g.Kv);  // (18): (23), (24) and every registered U_p
}

double Lyapunov(const Law& law, const ImpedanceGains& g, const Vec2& xi, const Vec2& xi_dot) {
  const double quadratic =
      xi.dot(g.Kv * xi) + 2.0 * xi.dot(g.Md * xi_dot) + xi_dot.dot(g.Md * xi_dot);  // (17)
  return 0.5 * quadratic + PotentialValue(law, g.Kp, xi);
}

double LyapunovRate(const Law& law, const ImpedanceGains& g, const Vec2& xi, const Vec2& xi_dot) {
  return -xi.dot(PotentialGradient(law, g.Kp, xi)) - xi_dot.dot((g.Kv - g.Md) * xi_dot);  // (20)
}

}  // namespace imp
