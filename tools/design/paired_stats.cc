#include "design/paired_stats.h"

#include <cmath>

#include "imp/error.h"

namespace imp::tools {
namespace {

// Continued fraction of the incomplete beta function (modified Lentz; Press et al., Numerical
// Recipes, 3rd ed., §6.4), converging for x < (a + 1)/(a + b + 2).
double BetaContinuedFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    for (int half = 0; half < 2; ++half) {
      d = 1.0 + aa * d;
      if (std::abs(d) < kTiny) d = kTiny;
      c = 1.0 + aa / c;
      if (std::abs(c) < kTiny) c = kTiny;
      d = 1.0 / d;
      const double step = d * c;
      h *= step;
      if (half == 1 && std::abs(step - 1.0) < 1e-15) return h;
      aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    }
  }
  return h;
}

// I_x(a, b), the regularised incomplete beta function.
double RegularizedBeta(double a, double b, double x) {
  if (x <= 0) return 0.0;
  if (x >= 1) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * BetaContinuedFraction(a, b, x) / a;
  return 1.0 - front * BetaContinuedFraction(b, a, 1.0 - x) / b;
}

// P(T <= t) for Student's t with ν degrees of freedom: 1 − ½ I_{ν/(ν+t²)}(ν/2, ½) for t > 0.
double StudentTCdf(double t, double dof) {
  const double tail = 0.5 * RegularizedBeta(0.5 * dof, 0.5, dof / (dof + t * t));
  return t > 0 ? 1.0 - tail : tail;
}

}  // namespace

double StudentTQuantile(double p, double dof) {
  ThrowUnless(p > 0 && p < 1 && dof >= 1, "StudentTQuantile: needs 0 < p < 1 and dof >= 1");
  double lo = -1e3, hi = 1e3;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * (1.0 + std::abs(lo)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (StudentTCdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SampleSummary Summarize(const std::vector<double>& values) {
  SampleSummary s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) return s;
  for (double v : values) s.mean += v;
  s.mean /= s.n;
  s.ci_low = s.ci_high = s.mean;
  if (s.n < 2) return s;
  double sq = 0;
  for (double v : values) sq += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(sq / (s.n - 1));
  const double half = StudentTQuantile(0.975, s.n - 1) * s.std / std::sqrt(s.n);
  s.ci_low = s.mean - half;
  s.ci_high = s.mean + half;
  return s;
}

SampleSummary SummarizePairedDifference(const std::vector<double>& a,
                                        const std::vector<double>& b) {
  ThrowUnless(a.size() == b.size(), "paired difference: the two laws need the same runs");
  std::vector<double> d(a.size());
  for (size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return Summarize(d);
}

}  // namespace imp::tools
