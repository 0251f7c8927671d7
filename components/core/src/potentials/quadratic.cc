// The PD potential of Example 3.1.1, eq. (23): U_p(ξ) = ½ ξᵀ Kp ξ, ∇U_p = Kp ξ.
// Source: the paper, §3.1.1 (the classical PD impedance law of Hogan's computed-torque form).

#include "imp/potential.h"
#include "potentials/axis_shapes.h"

namespace imp::potentials {
namespace {

class Quadratic final : public Potential {
 public:
  double Value(const Mat2& Kp, const Vec2& xi) const override { return 0.5 * xi.dot(Kp * xi); }
  Vec2 Gradient(const Mat2& Kp, const Vec2& xi) const override { return Kp * xi; }
  Mat2 Hessian(const Mat2& Kp, const Vec2&) const override { return Kp; }
  Vec2 GradientBound(const Mat2&) const override { return Vec2::Constant(kUnbounded); }
  double HessianBound(const Mat2& Kp) const override { return Norm2(Kp); }
};

}  // namespace

std::shared_ptr<const Potential> MakeQuadratic(const ConfigNode* params) {
  AllowOnly(params, {});
  return std::make_shared<Quadratic>();
}

}  // namespace imp::potentials
