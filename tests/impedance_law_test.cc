// Control accelerations (18), (23)–(25), the Lyapunov function (17), (20) and the design check
// (33).

#include "imp/impedance_law.h"

#include <gtest/gtest.h>

#include "imp/design_check.h"
#include "imp/error.h"

namespace imp {
namespace {

const ImpedanceGains kTable3;

TEST(ImpedanceLaw, GradientsAreThoseOfThePotentials) {
  const double d = 1e-6;
  for (Law law : {ParseLaw("pd"), ParseLaw("tanhd")}) {
    for (const Vec2& xi : {Vec2(0.01, -0.02), Vec2(0.8, 1.5), Vec2(-3.0, 0.2)}) {
      Vec2 numeric;
      for (int j = 0; j < 2; ++j) {
        const Vec2 e = Vec2::Unit(j) * d;
        numeric(j) =
            (PotentialValue(law, kTable3.Kp, xi + e) - PotentialValue(law, kTable3.Kp, xi - e)) /
            (2 * d);
      }
      EXPECT_LT((PotentialGradient(law, kTable3.Kp, xi) - numeric).norm(), 1e-5) << LawName(law);
    }
  }
  EXPECT_EQ(ParseLaw("tanhd").potential->Gradient(kTable3.Kp, Vec2(100, -100)),
            Vec2(600, -600));  // saturated
}

TEST(ImpedanceLaw, PdAndTanhDAreInstancesOfTheDesignTool) {
  ImpedanceError e;
  e.xi = Vec2(0.003, -0.001);
  e.xi_dot = Vec2(0.02, 0.01);
  e.x_tilde = Vec2(0.0, 0.0);
  e.xd_tilde = Vec2(0.0, 0.0);
  const Vec2 xdd_d(0.1, 0.2), xdd_fe(-0.05, 0.3), f(1, 2);
  const Mat2 Md_inv = kTable3.Md.inverse();
  const Vec2 pd = xdd_d - xdd_fe + Md_inv * (kTable3.Kp * e.xi + kTable3.Kv * e.xi_dot);  // (23)
  EXPECT_LT((ControlAcceleration(ParseLaw("pd"), kTable3, e, xdd_d, xdd_fe, f) - pd).norm(), 1e-12);
  const Vec2 th =
      xdd_d - xdd_fe +
      Md_inv * (kTable3.Kp * e.xi.array().tanh().matrix() + kTable3.Kv * e.xi_dot);  // (24)
  EXPECT_LT((ControlAcceleration(ParseLaw("tanhd"), kTable3, e, xdd_d, xdd_fe, f) - th).norm(),
            1e-12);
}

TEST(ImpedanceLaw, HoganIsTheDesiredImpedance) {
  ImpedanceError e;
  e.x_tilde = Vec2(0.01, 0.02);
  e.xd_tilde = Vec2(-0.1, 0.05);
  e.xi = e.xi_dot = Vec2::Zero();
  const Vec2 xdd_d(0.3, -0.2), f(4, -1);
  const Vec2 a = ControlAcceleration(ParseLaw("hogan"), kTable3, e, xdd_d, Vec2::Zero(), f);
  // Md (a − ẍ_d) = Kd x̃ + Bd ẋ̃ − f_e  (25)
  EXPECT_LT(
      (kTable3.Md * (a - xdd_d) - (kTable3.Kd * e.x_tilde + kTable3.Bd * e.xd_tilde - f)).norm(),
      1e-12);
}

TEST(ImpedanceLaw, LyapunovRateIsTheDerivativeAlongTheClosedLoop) {
  // Integrate (19) with a fine Euler step and compare ΔV/Δt with (20).
  for (Law law : {ParseLaw("pd"), ParseLaw("tanhd")}) {
    Vec2 xi(0.02, -0.01), xi_dot(0.1, 0.05);
    const double dt = 1e-7;
    const double V0 = Lyapunov(law, kTable3, xi, xi_dot);
    const Vec2 xi_ddot =
        -kTable3.Md.inverse() * (PotentialGradient(law, kTable3.Kp, xi) + kTable3.Kv * xi_dot);
    const double V1 = Lyapunov(law, kTable3, xi + dt * xi_dot, xi_dot + dt * xi_ddot);
    EXPECT_NEAR((V1 - V0) / dt, LyapunovRate(law, kTable3, xi, xi_dot), 1e-4) << LawName(law);
    EXPECT_LT(LyapunovRate(law, kTable3, xi, xi_dot), 0.0);
    EXPECT_GT(V0, 0.0);
  }
}

TEST(DesignCheck, AcceptsTable3) {
  for (Law law : {ParseLaw("pd"), ParseLaw("tanhd"), ParseLaw("hogan")}) {
    EXPECT_NO_THROW(CheckImpedanceDesign(law, kTable3, "gains"));
  }
}

std::string RefusalOf(Law law, const ImpedanceGains& g) {
  try {
    CheckImpedanceDesign(law, g, "cfg.yaml: controller.gains");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(DesignCheck, RefusesKvEqualToMd) {
  ImpedanceGains g;
  g.Kv = g.Md;
  const std::string m = RefusalOf(ParseLaw("pd"), g);
  EXPECT_NE(m.find("controller.gains.Kv"), std::string::npos) << m;
  EXPECT_NE(m.find("eq. 33"), std::string::npos) << m;
  EXPECT_NE(m.find("lambda_min(Kv) = 2"), std::string::npos) << m;
}

TEST(DesignCheck, RefusesANegativeGain) {
  ImpedanceGains g;
  g.Kp(1, 1) = -600;
  const std::string m = RefusalOf(ParseLaw("tanhd"), g);
  EXPECT_NE(m.find("Kp"), std::string::npos) << m;
  EXPECT_NE(m.find("-600"), std::string::npos) << m;
  EXPECT_NE(m.find("positive definite"), std::string::npos) << m;
}

TEST(DesignCheck, RefusesANonDiagonalMatrix) {
  ImpedanceGains g;
  g.Md(0, 1) = g.Md(1, 0) = 0.5;
  const std::string m = RefusalOf(ParseLaw("hogan"), g);
  EXPECT_NE(m.find("Md"), std::string::npos) << m;
  EXPECT_NE(m.find("diagonal"), std::string::npos) << m;
}

TEST(DesignCheck, RefusesAnUnstableFilter) {
  ImpedanceGains g;
  g.Bd(0, 0) = 0.0;
  EXPECT_NE(RefusalOf(ParseLaw("hogan"), g).find("Bd"), std::string::npos);
}

TEST(ImpedanceLaw, ParsesLawNames) {
  EXPECT_EQ(ParseLaw("tanhd").name, "tanhd");
  EXPECT_EQ(ParseLaw("tanhd").label, "Tanh-D (24)");
  EXPECT_THROW(ParseLaw("PID"), Error);
}

}  // namespace
}  // namespace imp
