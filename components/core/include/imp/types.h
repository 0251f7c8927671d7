#pragma once
// Fixed-size value types for the planar 2-DOF arm: no heap, no string-keyed maps.

#include <Eigen/Dense>

namespace imp {

using Vec2 = Eigen::Vector2d;              ///< Task (x, y) [m] or joint (q1, q2) [rad] 2-vectors.
using Mat2 = Eigen::Matrix2d;              ///< 2×2 matrices: J, M, C, gain matrices.
using Vec6 = Eigen::Matrix<double, 6, 1>;  ///< Raw wrench (fx, fy, fz [N], tx, ty, tz [N·m]).

}  // namespace imp
