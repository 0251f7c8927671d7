#include "imp/design_check.h"

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "imp/error.h"

namespace imp {
namespace {

std::string Show(const Mat2& m) {
  std::ostringstream s;
  s << "[[" << m(0, 0) << ", " << m(0, 1) << "], [" << m(1, 0) << ", " << m(1, 1) << "]]";
  return s.str();
}

// The reason `m` is not diagonal positive definite, or "" if it is.
std::string DiagonalPositiveProblem(const Mat2& m) {
  if (!m.allFinite()) return " = " + Show(m) + ": values must be finite";
  if (m(0, 1) != 0.0 || m(1, 0) != 0.0) return " = " + Show(m) + ": must be diagonal";
  if (m(0, 0) <= 0.0 || m(1, 1) <= 0.0) {
    return " = " + Show(m) + ": must be positive definite (diagonal > 0)";
  }
  return "";
}

}  // namespace

DesignViolation FindDesignViolation(Law law, const ImpedanceGains& g) {
  std::vector<std::pair<const char*, const Mat2*>> required = {
      {"Md", &g.Md}, {"Bd", &g.Bd}, {"Kd", &g.Kd}};
  if (law != Law::kHogan) required.insert(required.end(), {{"Kp", &g.Kp}, {"Kv", &g.Kv}});
  for (const auto& [name, m] : required) {
    const std::string problem = DiagonalPositiveProblem(*m);
    if (!problem.empty()) return {name, problem};
  }
  if (law == Law::kHogan) return {};
  const double kv_min = g.Kv.diagonal().minCoeff();
  const double md_max = g.Md.diagonal().maxCoeff();
  if (!(kv_min > md_max)) {
    std::ostringstream s;
    s << ": lambda_min(Kv) = " << kv_min << " must exceed lambda_max(Md) = " << md_max
      << " (eq. 33, Theorem 3.1)";
    return {"Kv", s.str()};
  }
  return {};
}

void CheckImpedanceDesign(Law law, const ImpedanceGains& g, const std::string& where) {
  const DesignViolation v = FindDesignViolation(law, g);
  if (v.gain != nullptr) throw Error(where + "." + v.gain + v.problem);
}

}  // namespace imp
