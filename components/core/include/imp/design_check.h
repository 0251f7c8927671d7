#pragma once
// Start-up check of Theorem 3.1's conditions (Appendix A, eq. 33) and of a stable force filter.

#include "imp/impedance_law.h"

namespace imp {

/// Throws imp::Error naming the parameter, its value and the broken condition unless: Kd, Bd, Md
/// are diagonal positive definite (a stable filter (8)); and, for the design-tool laws (23)–(24),
/// Kp, Kv are diagonal positive definite and λmin(Kv) > λmax(Md) (33). `where` prefixes the
/// message (e.g. "config.yaml: controller.gains").
void CheckImpedanceDesign(Law law, const ImpedanceGains& gains, const std::string& where);

/// The first gain that breaks those conditions and why (" = [[..]]: reason"), or {nullptr}.
struct DesignViolation {
  const char* gain = nullptr;  ///< "Md", "Bd", "Kd", "Kp" or "Kv"
  std::string problem;
};
DesignViolation FindDesignViolation(Law law, const ImpedanceGains& gains);

}  // namespace imp
