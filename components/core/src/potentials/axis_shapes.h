#pragma once
// Helpers shared by the shipped potentials (internal to imp_core): per-axis shape functions and
// the reading of per-axis shape parameters from `controller.law.params`.

#include <cmath>
#include <initializer_list>
#include <limits>

#include "imp/types.h"

namespace imp {

class ConfigNode;

namespace potentials {

/// ln cosh(x) without overflow for large |x| (the potential of (24)).
inline double LogCosh(double x) {
  const double a = std::abs(x);
  return a + std::log1p(std::exp(-2.0 * a)) - std::log(2.0);
}

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/// ‖Kp‖₂, the largest singular value of the gain.
double Norm2(const Mat2& Kp);

/// Refuses any key of `params` (may be null) outside `allowed`.
void AllowOnly(const ConfigNode* params, std::initializer_list<const char*> allowed);
/// `params.key` as one number for both axes or [x, y]; `fallback` if absent; every value must lie
/// in (lo, hi] (lo_open) or [lo, hi], else the error names the file, key and value.
Vec2 AxisValues(const ConfigNode* params, const char* key, const Vec2& fallback, double lo,
                bool lo_open, double hi);

}  // namespace potentials
}  // namespace imp
