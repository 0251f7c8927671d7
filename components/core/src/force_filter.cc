#include "imp/force_filter.h"

#include <cmath>

#include "imp/error.h"

namespace imp {
namespace {

// c = cosh(ωh) and S = sinh(ωh)/ω for ω² = s, continued analytically to s < 0 (cos, sin/ω_d) and
// by series near s = 0, so that the critically damped case needs no special formula.
void CoshAndSinhc(double s, double h, double* c, double* S) {
  const double u = s * h * h;
  if (std::abs(u) < 1e-6) {
    *c = 1.0 + u / 2.0 + u * u / 24.0;
    *S = h * (1.0 + u / 6.0 + u * u / 120.0);
  } else if (s > 0) {
    const double w = std::sqrt(s);
    *c = std::cosh(w * h);
    *S = std::sinh(w * h) / w;
  } else {
    const double w = std::sqrt(-s);
    *c = std::cos(w * h);
    *S = std::sin(w * h) / w;
  }
}

}  // namespace

DiscreteFilterAxis DiscretizeFilterAxis(double m_d, double b_d, double k_d, double h_s) {
  ThrowUnless(m_d > 0 && b_d > 0 && k_d > 0, "force filter: m_d, b_d, k_d must be positive");
  ThrowUnless(h_s > 0, "force filter: sampling period h must be positive");
  // λ₁,₂ = σ ± ω (51) with σ = −b/(2m), ω² = σ² − k/m.
  const double sigma = -b_d / (2.0 * m_d);
  const double omega_sq = sigma * sigma - k_d / m_d;
  double c = 0, S = 0;
  CoshAndSinhc(omega_sq, h_s, &c, &S);
  const double e = std::exp(sigma * h_s);
  const double alpha0 = e * (c - sigma * S);  // (49)
  const double alpha1 = e * S;                // (50)
  DiscreteFilterAxis a;
  a.m_d = m_d;
  a.b_d = b_d;
  a.k_d = k_d;
  a.Phi << alpha0, alpha1,  // (47)
      -(k_d / m_d) * alpha1, alpha0 - (b_d / m_d) * alpha1;
  // (48): Γ = A⁻¹(Φ − I)B, which integrates α₁ and α₀ − (b/m)α₁ in closed form.
  a.Gamma << (1.0 - alpha0) / k_d, alpha1 / m_d;
  return a;
}

ForceFilter::ForceFilter(const Vec2& Md, const Vec2& Bd, const Vec2& Kd, double h_s)
    : axes_{DiscretizeFilterAxis(Md(0), Bd(0), Kd(0), h_s),
            DiscretizeFilterAxis(Md(1), Bd(1), Kd(1), h_s)} {}

FilterOutput ForceFilter::Output(const Vec2& f_e_N) const {
  FilterOutput out;
  for (int i = 0; i < 2; ++i) {
    const DiscreteFilterAxis& a = axes_[i];
    out.x_fe(i) = z_(0, i);
    out.xd_fe(i) = z_(1, i);
    out.xdd_fe(i) = (f_e_N(i) - a.b_d * z_(1, i) - a.k_d * z_(0, i)) / a.m_d;  // (42)
  }
  return out;
}

void ForceFilter::Advance(const Vec2& f_e_N) {
  for (int i = 0; i < 2; ++i) {
    z_.col(i) = axes_[i].Phi * z_.col(i) + axes_[i].Gamma * f_e_N(i);  // (46)
  }
}

}  // namespace imp
