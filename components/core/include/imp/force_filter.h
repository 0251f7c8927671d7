#pragma once
// The force filter x_fe = F(s) f_e, F(s) = [s² Md + s Bd + Kd]⁻¹ (eqs. 7–8, 41–45), discretised
// by zero-order hold (eqs. 46–51) per task axis.

#include "imp/types.h"

namespace imp {

/// Zero-order-hold model z(k+1) = Φ z(k) + Γ f(k) of one axis m ẍ + b ẋ + k x = f (46–48).
struct DiscreteFilterAxis {
  Mat2 Phi;    ///< Φ = e^{A h} (47).
  Vec2 Gamma;  ///< Γ = ∫₀ʰ e^{Aσ} B dσ (48).
  double m_d = 1.0, b_d = 0.0, k_d = 1.0;
};

/// Discretises one axis exactly for under-, critically and over-damped parameters alike: the
/// paper's closed form (49–51) is rewritten with λ₁,₂ = σ ± ω so that the division by
/// λ₁ − λ₂ = 2ω is carried out analytically (sinh(ωh)/ω, sin(ω_d h)/ω_d, or its series).
/// Preconditions: m_d > 0, b_d > 0, k_d > 0, h > 0.
DiscreteFilterAxis DiscretizeFilterAxis(double m_d, double b_d, double k_d, double h_s);

/// Outputs of the filter at sample k, for both task axes.
struct FilterOutput {
  Vec2 x_fe;    ///< Adjustment vector x_fe [m] (9).
  Vec2 xd_fe;   ///< ẋ_fe [m/s] (12).
  Vec2 xdd_fe;  ///< ẍ_fe [m/s²] (13), from the continuous model at f(k).
};

/// The two-axis force filter with its state z = (x_f, ẋ_f) per axis (43).
class ForceFilter {
 public:
  /// Md, Bd, Kd are the diagonals [kg, N·s/m, N/m]; h is the sampling period [s].
  ForceFilter(const Vec2& Md, const Vec2& Bd, const Vec2& Kd, double h_s);

  /// x_fe, ẋ_fe of the current state and ẍ_fe = (f − b ẋ_fe − k x_fe)/m for the force f(k).
  FilterOutput Output(const Vec2& f_e_N) const;
  /// Advances the state by one sample with f(k) held over the period (46).
  void Advance(const Vec2& f_e_N);
  void Reset() { z_.setZero(); }

  const DiscreteFilterAxis& axis(int i) const { return axes_[i]; }

 private:
  DiscreteFilterAxis axes_[2];
  Eigen::Matrix<double, 2, 2> z_ = Eigen::Matrix<double, 2, 2>::Zero();  ///< Column i: axis i.
};

}  // namespace imp
