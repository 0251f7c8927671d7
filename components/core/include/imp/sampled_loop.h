#pragma once
// The closed loop as the computer runs it, beyond the paper's continuous-time proof: torque held
// over each period h (zero-order hold), velocity as joint_io estimates it, the force filter
// discretised exactly (46–51), linearised about ξ = 0 with the nominal model exact. The arm then
// obeys ẍ(t) = a_k + Λ⁻¹ (f_k − f(t)) within a period, f = K_e x + B_e ẋ: eq. (14) cancels the
// contact force measured at t_k, the wall acts on the rest through the task mobility Λ⁻¹ = J M⁻¹
// Jᵀ. The pose and velocity it is linearised about are the caller's (the arm where it really is, at
// the wall). Joint friction enters linearised about rest: the plant's acts continuously, its
// compensation in (14) is computed from the velocity estimate and held; near rest the smooth
// Coulomb term's slope f_c/ε makes both large (docs/design.md gives the size of the effect).

#include "imp/impedance_law.h"

namespace imp {

/// What the sampled loop sees besides the law and its gains.
struct SampledLoopModel {
  double h_s = 0.0025;  ///< Sampling period (timing.h_s).
  /// joint_io differentiates the angles, (q(k) − q(k−1))/h (the paper's); false: exact velocity.
  bool velocity_differenced = true;
  double velocity_cutoff_hz = 0.0;  ///< joint_io's first-order filter on that difference; 0: none.
  /// Wall stiffness k_e n nᵀ in the task frame [N/m] (6); zero: free space.
  Mat2 contact_stiffness_N_m = Mat2::Zero();
  /// The wall's force per velocity there [N·s/m]: its damping b_e n nᵀ and the tangential slope
  /// μ f_n/v_s of its smooth Coulomb friction (the sensor measures both at t_k, (14) cancels them).
  Mat2 contact_damping_Ns_m = Mat2::Zero();
  /// Task mobility Λ⁻¹ = J M⁻¹ Jᵀ of the arm at the contact [1/kg].
  Mat2 task_mobility_1_kg = Mat2::Zero();
  /// The plant's joint friction linearised about rest, ∂f_r/∂q̇ = f_v + f_c/ε, as task-space
  /// damping per unit mass J M⁻¹ (∂f_r/∂q̇) J⁻¹ [1/s]: ẍ gains −P ẋ(t) within the period.
  Mat2 friction_plant_1_s = Mat2::Zero();
  /// The same of the controller's nominal friction, which (14) compensates from the velocity
  /// estimate v̂_k and holds over the period: ẍ gains +C v̂_k [1/s].
  Mat2 friction_compensation_1_s = Mat2::Zero();
};

/// The one-period transition matrix of the linearised loop (state: x, ẋ, filter x_f, ẋ_f, and the
/// velocity estimator's memory, 2 axes each; the arm's period by the matrix exponential). `hessian`
/// is ∇²U_p(0) (unused for Hogan's law).
Eigen::MatrixXd SampledLoopMatrix(const Law& law, const ImpedanceGains& gains, const Mat2& hessian,
                                  const SampledLoopModel& model);

/// Spectral radius of SampledLoopMatrix: below 1 the sampled loop is asymptotically stable.
double SampledLoopRadius(const Law& law, const ImpedanceGains& gains, const Mat2& hessian,
                         const SampledLoopModel& model);

/// The largest h' such that the loop is stable for every period up to h' (first crossing of
/// radius 1, scanning from 10 µs in 2 % steps, then bisected to 1e-6 relative); h' = 1 s if
/// none is found below it, 0 if the loop is unstable already at 10 µs.
double LargestStablePeriod(const Law& law, const ImpedanceGains& gains, const Mat2& hessian,
                           SampledLoopModel model);

}  // namespace imp
