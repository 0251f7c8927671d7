#include "imp/impedance_law.h"

#include <cmath>

#include "imp/error.h"

namespace imp {
namespace {

// ln cosh(x) without overflow for large |x|.
double LogCosh(double x) {
  const double a = std::abs(x);
  return a + std::log1p(std::exp(-2.0 * a)) - std::log(2.0);
}

// Hogan's law has no potential; monitoring uses the PD one.
Law PotentialLaw(Law law) { return law == Law::kTanhD ? Law::kTanhD : Law::kPd; }

}  // namespace

Law ParseLaw(const std::string& name) {
  if (name == "pd") return Law::kPd;
  if (name == "tanhd") return Law::kTanhD;
  if (name == "hogan") return Law::kHogan;
  throw Error("unknown control law '" + name + "' (expected pd, tanhd or hogan)");
}

const char* LawName(Law law) {
  switch (law) {
    case Law::kPd:
      return "pd";
    case Law::kTanhD:
      return "tanhd";
    case Law::kHogan:
      return "hogan";
  }
  return "?";
}

Vec2 PdGradient(const Mat2& Kp, const Vec2& xi) { return Kp * xi; }

Vec2 TanhGradient(const Mat2& Kp, const Vec2& xi) { return Kp * xi.array().tanh().matrix(); }

double Potential(Law law, const Mat2& Kp, const Vec2& xi) {
  if (PotentialLaw(law) == Law::kTanhD) {
    return Kp(0, 0) * LogCosh(xi(0)) + Kp(1, 1) * LogCosh(xi(1));
  }
  return 0.5 * xi.dot(Kp * xi);
}

Vec2 PotentialGradient(Law law, const Mat2& Kp, const Vec2& xi) {
  return PotentialLaw(law) == Law::kTanhD ? TanhGradient(Kp, xi) : PdGradient(Kp, xi);
}

Vec2 DesignToolAcceleration(const Vec2& xdd_d, const Vec2& xdd_fe, const Vec2& grad_Up,
                            const Vec2& xi_dot, const Mat2& Md, const Mat2& Kv) {
  return xdd_d - xdd_fe + Md.inverse() * (grad_Up + Kv * xi_dot);  // (18)
}

Vec2 HoganAcceleration(const Vec2& xdd_d, const Vec2& x_tilde, const Vec2& xd_tilde,
                       const Vec2& f_e, const ImpedanceGains& g) {
  return xdd_d + g.Md.inverse() * (g.Kd * x_tilde + g.Bd * xd_tilde - f_e);  // (25)
}

Vec2 ControlAcceleration(Law law, const ImpedanceGains& g, const ImpedanceError& e,
                         const Vec2& xdd_d, const Vec2& xdd_fe, const Vec2& f_e) {
  switch (law) {
    case Law::kPd:  // (23)
      return DesignToolAcceleration(xdd_d, xdd_fe, PdGradient(g.Kp, e.xi), e.xi_dot, g.Md, g.Kv);
    case Law::kTanhD:  // (24)
      return DesignToolAcceleration(xdd_d, xdd_fe, TanhGradient(g.Kp, e.xi), e.xi_dot, g.Md, g.Kv);
    case Law::kHogan:  // (25)
      return HoganAcceleration(xdd_d, e.x_tilde, e.xd_tilde, f_e, g);
  }
  return Vec2::Zero();
}

double Lyapunov(Law law, const ImpedanceGains& g, const Vec2& xi, const Vec2& xi_dot) {
  const double quadratic =
      xi.dot(g.Kv * xi) + 2.0 * xi.dot(g.Md * xi_dot) + xi_dot.dot(g.Md * xi_dot);  // (17)
  return 0.5 * quadratic + Potential(law, g.Kp, xi);
}

double LyapunovRate(Law law, const ImpedanceGains& g, const Vec2& xi, const Vec2& xi_dot) {
  return -xi.dot(PotentialGradient(law, g.Kp, xi)) - xi_dot.dot((g.Kv - g.Md) * xi_dot);  // (20)
}

}  // namespace imp
