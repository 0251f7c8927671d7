// The ZOH force filter (46–51) against the matrix exponential, for every damping regime.

#include "imp/force_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "imp/error.h"

namespace imp {
namespace {

// Reference: exp([[A, B], [0, 0]] h) = [[Φ, Γ], [0, 1]] (Van Loan).
void Reference(double m, double b, double k, double h, Mat2* Phi, Vec2* Gamma) {
  Eigen::Matrix3d aug = Eigen::Matrix3d::Zero();
  aug.block<2, 2>(0, 0) << 0, 1, -k / m, -b / m;
  aug.block<2, 1>(0, 2) << 0, 1 / m;
  const Eigen::Matrix3d e = (aug * h).exp();
  *Phi = e.block<2, 2>(0, 0);
  *Gamma = e.block<2, 1>(0, 2);
}

struct Case {
  const char* regime;
  double m, b, k, h;
};

class FilterRegimes : public ::testing::TestWithParam<Case> {};

TEST_P(FilterRegimes, MatchesMatrixExponential) {
  const Case c = GetParam();
  Mat2 Phi;
  Vec2 Gamma;
  Reference(c.m, c.b, c.k, c.h, &Phi, &Gamma);
  const DiscreteFilterAxis a = DiscretizeFilterAxis(c.m, c.b, c.k, c.h);
  EXPECT_LT((a.Phi - Phi).cwiseAbs().maxCoeff(), 1e-12 * (1 + Phi.cwiseAbs().maxCoeff()))
      << c.regime;
  EXPECT_LT((a.Gamma - Gamma).cwiseAbs().maxCoeff(), 1e-9 * Gamma.cwiseAbs().maxCoeff())
      << c.regime;
}

// b² − 4km < 0, = 0, > 0, and just either side of critical where (49–51) divide by ~0.
INSTANTIATE_TEST_SUITE_P(
    Damping, FilterRegimes,
    ::testing::Values(Case{"paper Table 3 (over-damped)", 2, 25, 10, 0.0025},
                      Case{"under-damped", 2, 1, 100, 0.0025},
                      Case{"critically damped", 2, 2 * std::sqrt(2.0 * 10.0), 10, 0.0025},
                      Case{"critical + 1e-9", 2, 2 * std::sqrt(2.0 * 10.0) + 1e-9, 10, 0.0025},
                      Case{"critical - 1e-9", 2, 2 * std::sqrt(2.0 * 10.0) - 1e-9, 10, 0.0025},
                      Case{"stiff under-damped, long h", 1, 5, 1e4, 0.01},
                      Case{"strongly over-damped", 1, 1e3, 1, 0.0025}));

TEST(ForceFilter, SteadyStateIsForceOverStiffness) {
  ForceFilter filter(Vec2(2, 2), Vec2(25, 25), Vec2(10, 10), 0.0025);
  const Vec2 f(3.0, -1.5);
  for (int i = 0; i < 20000; ++i) filter.Advance(f);  // 50 s ≫ the slow time constant b/k
  const FilterOutput out = filter.Output(f);
  EXPECT_NEAR(out.x_fe(0), 0.3, 1e-9);
  EXPECT_NEAR(out.x_fe(1), -0.15, 1e-9);
  EXPECT_NEAR(out.xd_fe.norm(), 0.0, 1e-9);
  EXPECT_NEAR(out.xdd_fe.norm(), 0.0, 1e-9);
}

TEST(ForceFilter, StepResponseFollowsTheContinuousModelExactlyAtSamples) {
  // With f held constant, ZOH is exact: compare with the analytic over-damped step response.
  const double m = 2, b = 25, k = 10, h = 0.0025, f = 1.0;
  ForceFilter filter(Vec2(m, m), Vec2(b, b), Vec2(k, k), h);
  const double disc = std::sqrt(b * b - 4 * k * m);
  const double l1 = (-b + disc) / (2 * m), l2 = (-b - disc) / (2 * m);  // (51)
  for (int n = 1; n <= 800; ++n) {
    filter.Advance(Vec2(f, f));
    const double t = n * h;
    const double x = f / k * (1 + (l2 * std::exp(l1 * t) - l1 * std::exp(l2 * t)) / (l1 - l2));
    ASSERT_NEAR(filter.Output(Vec2(f, f)).x_fe(0), x, 1e-12) << "t = " << t;
  }
}

TEST(ForceFilter, RefusesUnstableParameters) {
  EXPECT_THROW(DiscretizeFilterAxis(2, 0, 10, 0.0025), Error);
  EXPECT_THROW(DiscretizeFilterAxis(-2, 25, 10, 0.0025), Error);
  EXPECT_THROW(DiscretizeFilterAxis(2, 25, 10, 0.0), Error);
}

}  // namespace
}  // namespace imp
