#include "imp/potential.h"

namespace imp {

Mat2 Potential::Hessian(const Mat2& Kp, const Vec2& xi_m) const {
  constexpr double kStep_m = 1e-7;
  Mat2 H;
  for (int j = 0; j < 2; ++j) {
    const Vec2 d = Vec2::Unit(j) * kStep_m;
    H.col(j) = (Gradient(Kp, xi_m + d) - Gradient(Kp, xi_m - d)) / (2.0 * kStep_m);
  }
  return H;
}

}  // namespace imp
