#pragma once
// Inverse-dynamics torque (eq. 14) with the right pseudo-inverse (15) and a damped inverse near
// singular configurations.

#include <Eigen/Dense>

#include "imp/arm_model.h"
#include "imp/types.h"

namespace imp {

/// Right pseudo-inverse J† = Jᵀ (J Jᵀ)⁻¹ (15) of a full-row-rank m×n Jacobian (m ≤ n); equals
/// J⁻¹ when J is square.
template <int M, int N>
Eigen::Matrix<double, N, M> RightPseudoInverse(const Eigen::Matrix<double, M, N>& J) {
  static_assert(M <= N, "right pseudo-inverse needs at least as many joints as task dimensions");
  const Eigen::Matrix<double, M, M> JJt = J * J.transpose();
  return J.transpose() * JJt.inverse();
}

/// Damped right inverse J#: exactly J† while σ_min(J) ≥ ε; below ε it becomes
/// Jᵀ (J Jᵀ + λ² I)⁻¹ with λ² = λ_max² (1 − (σ_min/ε)²), which keeps torques bounded at and
/// through a singularity (damped least squares, Nakamura & Hanafusa).
struct SingularityPolicy {
  double sigma_threshold_m = 0.01;  ///< ε [m/rad].
  double max_damping_m = 0.05;      ///< λ_max [m/rad].
};

/// Result of one torque computation.
struct TorqueResult {
  Vec2 tau_Nm;                 ///< Joint torques τ (14).
  double sigma_min = 0;        ///< Smallest singular value of J [m/rad].
  bool near_singular = false;  ///< True when the damped inverse was used.
};

/// Damped inverse of a 2×2 Jacobian under `policy`; also reports σ_min.
Mat2 DampedInverse(const Mat2& J, const SingularityPolicy& policy, double* sigma_min);

/// Eq. (14): τ = M J⁻¹ [a − J̇ q̇] + C q̇ + g + f_r + Jᵀ f_e, computed from the model's terms.
TorqueResult InverseDynamicsTorque(const ArmTerms& terms, const Vec2& a, const Vec2& f_e,
                                   const SingularityPolicy& policy);

}  // namespace imp
