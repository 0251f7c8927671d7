#pragma once
// Potentials U_p(ξ) of the design tool (§3, Theorem 3.1): every U_p with U_p(0) = 0, ∇U_p(0) = 0,
// U_p(ξ) > 0 and ξᵀ∇U_p(ξ) > 0 for ξ ≠ 0 gives, through eq. (18), an asymptotically stable
// impedance law when λmin(Kv) > λmax(Md) (33). The shipped ones are listed in
// src/potential_registry.cc; docs/design.md says how to add one.

#include <memory>
#include <string>

#include "imp/types.h"

namespace imp {

class ConfigNode;

/// One potential U_p(ξ), scaled by the diagonal gain Kp of the configuration, with its gradient
/// (the restoring term of (18)) and the bounds the design check verifies. ξ is in metres, Kp in
/// N/m as written in `controller.gains`; U_p is then in N·m (J) and ∇U_p in N. An implementation
/// is constant after construction and evaluates without allocating (it runs in the control cycle).
class Potential {
 public:
  virtual ~Potential() = default;

  /// U_p(ξ).
  virtual double Value(const Mat2& Kp, const Vec2& xi_m) const = 0;
  /// ∇U_p(ξ).
  virtual Vec2 Gradient(const Mat2& Kp, const Vec2& xi_m) const = 0;
  /// ∇²U_p(ξ), the Jacobian of the gradient (the linearisation about ξ = 0 uses it). The default
  /// differentiates Gradient numerically (central differences, step 1e-7 m).
  virtual Mat2 Hessian(const Mat2& Kp, const Vec2& xi_m) const;
  /// Per axis, sup over ξ of |∂U_p/∂ξ_i| [N]; +inf where the force grows without bound.
  virtual Vec2 GradientBound(const Mat2& Kp) const = 0;
  /// sup over ξ of ‖∇²U_p(ξ)‖₂ [N/m]: the Lipschitz constant of ∇U_p.
  virtual double HessianBound(const Mat2& Kp) const = 0;
  /// The shape parameters as "key=value, ..." for logs and the check's report; "" if none.
  virtual std::string Parameters() const { return ""; }
};

/// How a registered law is made from its `controller.law.params` (null: none written, defaults).
/// Returns null for a law without a potential (Hogan's (25)).
using PotentialFactory = std::shared_ptr<const Potential> (*)(const ConfigNode* params);

}  // namespace imp
