#include "imp/inverse_dynamics.h"

#include <cmath>

namespace imp {

Mat2 DampedInverse(const Mat2& J, const SingularityPolicy& policy, double* sigma_min) {
  // Singular values of a 2×2 matrix in closed form (no iteration, no allocation).
  const double frob_sq = J.squaredNorm();
  const double det = J.determinant();
  const double disc = std::sqrt(std::max(0.0, frob_sq * frob_sq - 4.0 * det * det));
  const double s_min = std::sqrt(std::max(0.0, 0.5 * (frob_sq - disc)));
  *sigma_min = s_min;
  const double eps = policy.sigma_threshold_m;
  if (s_min >= eps) return RightPseudoInverse<2, 2>(J);
  const double r = s_min / eps;
  const double lambda_sq = policy.max_damping_m * policy.max_damping_m * (1.0 - r * r);
  return J.transpose() * (J * J.transpose() + lambda_sq * Mat2::Identity()).inverse();
}

TorqueResult InverseDynamicsTorque(const ArmTerms& t, const Vec2& a, const Vec2& f_e,
                                   const SingularityPolicy& policy) {
  TorqueResult r;
  const Mat2 J_inv = DampedInverse(t.J, policy, &r.sigma_min);
  r.near_singular = r.sigma_min < policy.sigma_threshold_m;
  r.tau_Nm =
      t.M * (J_inv * (a - t.Jdot_qd)) + t.C_qd + t.g + t.f_r + t.J.transpose() * f_e;  // (14)
  return r;
}

}  // namespace imp
