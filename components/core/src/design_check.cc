#include "imp/design_check.h"

#include <cmath>
#include <sstream>

#include "imp/error.h"

namespace imp {
namespace {

std::string Show(const Mat2& m) {
  std::ostringstream s;
  s << "[[" << m(0, 0) << ", " << m(0, 1) << "], [" << m(1, 0) << ", " << m(1, 1) << "]]";
  return s.str();
}

void RequireDiagonalPositive(const Mat2& m, const char* name, const std::string& where) {
  if (!m.allFinite()) throw Error(where + "." + name + " = " + Show(m) + ": values must be finite");
  if (m(0, 1) != 0.0 || m(1, 0) != 0.0) {
    throw Error(where + "." + name + " = " + Show(m) + ": must be diagonal");
  }
  if (m(0, 0) <= 0.0 || m(1, 1) <= 0.0) {
    throw Error(where + "." + name + " = " + Show(m) +
                ": must be positive definite (diagonal > 0)");
  }
}

}  // namespace

void CheckImpedanceDesign(Law law, const ImpedanceGains& g, const std::string& where) {
  RequireDiagonalPositive(g.Md, "Md", where);
  RequireDiagonalPositive(g.Bd, "Bd", where);
  RequireDiagonalPositive(g.Kd, "Kd", where);
  if (law == Law::kHogan) return;
  RequireDiagonalPositive(g.Kp, "Kp", where);
  RequireDiagonalPositive(g.Kv, "Kv", where);
  const double kv_min = g.Kv.diagonal().minCoeff();
  const double md_max = g.Md.diagonal().maxCoeff();
  if (!(kv_min > md_max)) {
    std::ostringstream s;
    s << where << ".Kv: lambda_min(Kv) = " << kv_min << " must exceed lambda_max(Md) = " << md_max
      << " (eq. 33, Theorem 3.1)";
    throw Error(s.str());
  }
}

}  // namespace imp
