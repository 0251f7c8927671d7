#include "imp/config_range.h"

#include <cstdio>

namespace imp {
namespace {

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

bool Inside(double v, double lo, double hi) { return v >= lo && v <= hi; }

[[noreturn]] void Refuse(const ConfigNode& at, double value, const std::string& allowed) {
  at.Fail(Number(value) + " is outside the allowed range " + allowed);
}

template <class Vector>
void CheckElements(const ConfigNode& n, const std::string& key, const Vector& value,
                   const Range& range) {
  if (!n.Has(key)) return;
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    if (!Inside(value(i), range.lo, range.hi)) {
      Refuse(n[key].At(static_cast<std::size_t>(i)), value(i), RangeText(range));
    }
  }
}

}  // namespace

std::string RangeText(const Range& range) {
  const std::string unit = range.unit[0] == '\0' ? "" : std::string(" ") + range.unit;
  return "[" + Number(range.lo) + ", " + Number(range.hi) + "]" + unit;
}

void CheckRange(const ConfigNode& n, const std::string& key, double value, const Range& range) {
  if (n.Has(key) && !Inside(value, range.lo, range.hi)) Refuse(n[key], value, RangeText(range));
}

void CheckRange(const ConfigNode& n, const std::string& key, const Vec2& value,
                const Range& range) {
  CheckElements(n, key, value, range);
}

void CheckRange(const ConfigNode& n, const std::string& key, const Vec6& value,
                const Range& range) {
  CheckElements(n, key, value, range);
}

void CheckRange(const ConfigNode& n, const std::string& key, const Mat2& value,
                const Range& range) {
  if (!n.Has(key)) return;
  const ConfigNode m = n[key];
  const bool diagonal_shorthand = !m.At(0).IsSequence();  // [a, b] is diag(a, b)
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const double v = value(i, j);
      const bool ok = i == j ? Inside(v, range.lo, range.hi) : Inside(v, -range.hi, range.hi);
      if (ok) continue;
      const ConfigNode at = diagonal_shorthand
                                ? m.At(static_cast<std::size_t>(i))
                                : m.At(static_cast<std::size_t>(i)).At(static_cast<std::size_t>(j));
      const Range off{-range.hi, range.hi, range.unit};
      Refuse(at, v, i == j ? RangeText(range) : RangeText(off) + " (off-diagonal)");
    }
  }
}

}  // namespace imp
