#pragma once
// Start-up check of Theorem 3.1's conditions (Appendix A, eq. 33) and of a stable force filter;
// and the design tool's full check (imp_design check, and every controller at start-up): the
// potential's properties over a ball covering the task, (33), the filter (8), and the sampled-data
// loop at h (imp/sampled_loop.h).

#include <string>
#include <vector>

#include "imp/impedance_law.h"
#include "imp/sampled_loop.h"

namespace imp {

/// Throws imp::Error naming the parameter, its value and the broken condition unless: Kd, Bd, Md
/// are diagonal positive definite (a stable filter (8)); and, for the design-tool laws (23)–(24),
/// Kp, Kv are diagonal positive definite and λmin(Kv) > λmax(Md) (33). `where` prefixes the
/// message (e.g. "config.yaml: controller.gains").
void CheckImpedanceDesign(const Law& law, const ImpedanceGains& gains, const std::string& where);

/// The first gain that breaks those conditions and why (" = [[..]]: reason"), or {nullptr}.
struct DesignViolation {
  const char* gain = nullptr;  ///< "Md", "Bd", "Kd", "Kp" or "Kv"
  std::string problem;
};
DesignViolation FindDesignViolation(const Law& law, const ImpedanceGains& gains);

/// One condition of the design check: its measured value against its limit. `margin` is how far
/// from failing, relative to the limit (> 0 passes; e.g. h_max/h − 1).
struct CheckRow {
  std::string name;       ///< Stable key: "potential_positive", "eq33", "sampled_h_max", ...
  std::string condition;  ///< What must hold, with the equation, e.g. "lambda_min(Kv) > ...".
  double value = 0, limit = 0, margin = 0;
  bool pass = false;
  std::string note;  ///< Where the value was found (e.g. the worst ξ), or why the row is moot.
};

/// An operating point of the arm on its path (where it really is: against the wall when the
/// desired point is beyond it), which the sampled loop is linearised about.
struct ContactPose {
  double t_s = 0;           ///< When the arm is there.
  bool in_contact = true;   ///< Touching the wall (its stiffness enters) or free.
  Mat2 task_mobility_1_kg;  ///< Λ⁻¹ = J M⁻¹ Jᵀ there.
  /// Friction and wall damping at the state there, as in SampledLoopModel.
  Mat2 friction_plant_1_s = Mat2::Zero(), friction_compensation_1_s = Mat2::Zero();
  Mat2 contact_damping_Ns_m = Mat2::Zero();
};

/// Everything the check needs: the law, the gains, the loop around them and the task's size.
struct DesignCheckSetup {
  Law law = ParseLaw("pd");
  ImpedanceGains gains;
  /// Free space is always checked with it; with a wall, also every operating point below.
  SampledLoopModel loop;
  std::vector<ContactPose> contact_poses;
  /// Radius of the ball of ξ the potential is checked on [m]: 2 (l1 + l2), the distance of any
  /// two points of the workspace, covers every x_d − x (x_fe adds at most f/Kd, far less).
  double task_radius_m = 2.26;
};

/// Sampling of the ball: radii geometric from 1e-6 R to R (20 per decade, so every scale is
/// resolved alike), 256 directions (the axes among them). Not a proof: a potential could fail
/// between samples only by a sign change of U_p or ξᵀ∇U_p narrower than 1/20 decade or 1.4°.
/// ∇U_p is checked against U_p by the line integral U_p(ξ) − U_p(0) = ∫₀¹ ξᵀ∇U_p(sξ) ds
/// (Simpson, 64 panels; relative to |ΔU_p| + |ξ||∇U_p|, limit 1e-2: a kink like sat_pd's costs
/// ~1e-3, a wrong sign 0.5), which needs no difference of nearly equal values of U_p.
inline constexpr int kCheckRadii = 121, kCheckDirections = 256;

/// The rows, in the order printed: potential_zero, gradient_zero, potential_positive,
/// gradient_outward, gradient_consistent, gradient_bound, hessian_bound (design-tool laws only),
/// gains_positive, eq33 (design-tool laws only), filter_stable, sampled_radius, sampled_h_max.
std::vector<CheckRow> CheckDesign(const DesignCheckSetup& setup);
/// The failed rows of `rows` as "name: condition (value v, limit l)" lines; "" if all pass.
std::string FailedRows(const std::vector<CheckRow>& rows);

}  // namespace imp
