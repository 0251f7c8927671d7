#pragma once
// The physically meaningful range of every number of a configuration: one check, one wording
// ("file:line:col: controller.gains.Kp[0]: 1e+308 is outside the allowed range [0, 1e+06] N/m"),
// used by every loader after its own checks (docs/configuration.md lists the ranges).

#include <string>

#include "imp/config_node.h"
#include "imp/types.h"

namespace imp {

/// The closed interval [lo, hi] a configuration number must lie in, and its unit for messages.
struct Range {
  double lo;
  double hi;
  const char* unit;  ///< "N/m", "s", "" (a count or a factor)
};

/// "[lo, hi] unit", as messages and docs write a range.
std::string RangeText(const Range& range);

/// Throws "<where key>: <value> is outside the allowed range [lo, hi] unit" unless `value`
/// (read from `n[key]`) lies in `range`; nothing if `n` has no `key` (the default is used).
void CheckRange(const ConfigNode& n, const std::string& key, double value, const Range& range);
/// Each element of a 2- or 6-vector, reported at the element (`key[i]`).
void CheckRange(const ConfigNode& n, const std::string& key, const Vec2& value, const Range& range);
void CheckRange(const ConfigNode& n, const std::string& key, const Vec6& value, const Range& range);
/// A gain matrix: each diagonal entry in `range`, each off-diagonal entry in [-hi, hi]
/// (definiteness is the design check's rule, not this one's).
void CheckRange(const ConfigNode& n, const std::string& key, const Mat2& value, const Range& range);

}  // namespace imp
