// L2 norms (29–30), peaks and the interaction index (31).

#include "imp/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace imp {
namespace {

TEST(Metrics, L2NormOfASinusoidIsItsRms) {
  const double h = 0.0025;
  MetricsAccumulator acc(h);
  for (int k = 0; k < 4000; ++k) {  // 10 s, ten whole periods
    const double t = k * h;
    MetricSample s;
    s.xi_m = Vec2(0.01 * std::sin(2 * M_PI * t), 0.0);
    s.xi_dot_m_s = Vec2(0.0, 0.02);
    s.x_m = Vec2(t, -t);
    s.f_e_N = Vec2(t < 5 ? 0.0 : 3.0, t < 5 ? 0.0 : 4.0);
    s.tau_Nm = Vec2(-7.0 * std::sin(t), 2.0);
    acc.Add(s);
  }
  const RunMetrics m = acc.Result();
  EXPECT_NEAR(m.duration_s, 10.0, 1e-12);
  EXPECT_NEAR(m.xi_L2_m, 0.01 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(m.xi_dot_L2_m_s, 0.02, 1e-12);
  EXPECT_NEAR(m.f_max_N, 5.0, 1e-12);
  EXPECT_NEAR(m.tau_peak_Nm(0), 7.0, 1e-4);
  EXPECT_NEAR(m.tau_rms_Nm(1), 2.0, 1e-12);
  EXPECT_NEAR(m.x_final_m(0), 3999 * h, 1e-12);
}

TEST(Metrics, InteractionIndexAddsTrackingAndForceTerms) {
  EXPECT_NEAR(InteractionIndex(Vec2(0.1, 0), Vec2(1, 0), Vec2(3, 4), 100.0), 0.01 + 0.25, 1e-12);
  EXPECT_NEAR(InteractionIndex(Vec2(0.1, 0), Vec2(1, 0), Vec2(0, 0), 0.0), 0.01, 1e-12);
}

}  // namespace
}  // namespace imp
