#pragma once
// Control accelerations a of the inverse-dynamics law: the design tool (eq. 18) with its PD (23)
// and Tanh-D (24) instances, and Hogan's impedance law (25); Lyapunov function V (17), V̇ (20).

#include <memory>
#include <string>

#include "imp/potential.h"
#include "imp/types.h"

namespace imp {

/// A control law, made once from the registry (imp/potential_registry.h): the design tool (18)
/// with the potential U_p, or Hogan's impedance law (25) when `potential` is null.
struct Law {
  std::string name;   ///< Registry name: configuration, --law, ControllerState.law.
  std::string label;  ///< For tables and plots, e.g. "Tanh-D (24)".
  std::shared_ptr<const Potential> potential;
  /// U_p of V (17) and V̇ (20): `potential`, or for Hogan's law the PD one (23), so that runs
  /// stay comparable.
  std::shared_ptr<const Potential> monitored;
};

/// Laws are the same law when their names are (parameters are part of the configuration).
inline bool operator==(const Law& a, const Law& b) { return a.name == b.name; }
inline bool operator!=(const Law& a, const Law& b) { return !(a == b); }

/// The registered law `name` with its potential's parameters from `params` (null: defaults);
/// throws imp::Error naming the registered laws if there is none of that name.
Law MakeLaw(const std::string& name, const ConfigNode* params);
/// MakeLaw(name) with default parameters.
Law ParseLaw(const std::string& name);
inline const char* LawName(const Law& law) { return law.name.c_str(); }

/// Gains of Table 3. Kp, Kv are used by (23)–(24); Md, Bd, Kd by the force filter (8) and (25).
struct ImpedanceGains {
  Mat2 Kp = Vec2(600, 600).asDiagonal();  ///< [N/m] (per unit mass of Md: see (18)).
  Mat2 Kv = Vec2(60, 60).asDiagonal();    ///< [N·s/m].
  Mat2 Kd = Vec2(10, 10).asDiagonal();    ///< Desired stiffness [N/m].
  Mat2 Bd = Vec2(25, 25).asDiagonal();    ///< Desired damping [N·s/m].
  Mat2 Md = Vec2(2, 2).asDiagonal();      ///< Desired inertia [kg].
};

/// Errors that the laws act on at one sample, all in the base frame.
struct ImpedanceError {
  Vec2 xi;        ///< ξ = x̃ − x_fe [m] (9).
  Vec2 xi_dot;    ///< ξ̇ = ẋ̃ − ẋ_fe [m/s] (12).
  Vec2 x_tilde;   ///< x̃ = x_d − x [m].
  Vec2 xd_tilde;  ///< ẋ̃ = ẋ_d − ẋ [m/s].
};

/// U_p(ξ) of law.monitored [N·m].
double PotentialValue(const Law& law, const Mat2& Kp, const Vec2& xi);
/// ∇U_p(ξ) of law.monitored [N].
Vec2 PotentialGradient(const Law& law, const Mat2& Kp, const Vec2& xi);

/// Eq. (18): a = ẍ_d − ẍ_fe + Md⁻¹ [∇U_p(ξ) + Kv ξ̇], for any gradient ∇U_p.
Vec2 DesignToolAcceleration(const Vec2& xdd_d, const Vec2& xdd_fe, const Vec2& grad_Up,
                            const Vec2& xi_dot, const Mat2& Md, const Mat2& Kv);

/// Eq. (25): a = ẍ_d + Md⁻¹ [Kd x̃ + Bd ẋ̃ − f_e].
Vec2 HoganAcceleration(const Vec2& xdd_d, const Vec2& x_tilde, const Vec2& xd_tilde,
                       const Vec2& f_e, const ImpedanceGains& gains);

/// The acceleration of `law`: (18) with its potential, or (25).
Vec2 ControlAcceleration(const Law& law, const ImpedanceGains& gains, const ImpedanceError& e,
                         const Vec2& xdd_d, const Vec2& xdd_fe, const Vec2& f_e);

/// Eq. (17): V = ½ [ξ; ξ̇]ᵀ [[Kv, Md], [Md, Md]] [ξ; ξ̇] + U_p(ξ). For Hogan's law, which has no
/// U_p of its own, the PD potential with Kp is used so that runs stay comparable.
double Lyapunov(const Law& law, const ImpedanceGains& gains, const Vec2& xi, const Vec2& xi_dot);
/// Eq. (20): V̇ = −ξᵀ ∇U_p(ξ) − ξ̇ᵀ (Kv − Md) ξ̇ along the closed loop (19).
double LyapunovRate(const Law& law, const ImpedanceGains& gains, const Vec2& xi,
                    const Vec2& xi_dot);

}  // namespace imp
