// The Tanh-D potential of Example 3.1.2, eq. (24): U_p(ξ) = Σ kp_i ln cosh ξ_i,
// ∇U_p = Kp tanh(ξ). Bounded restoring force |∂U_p/∂ξ_i| < kp_i. Source: the paper, §3.1.2.

#include "imp/potential.h"
#include "potentials/axis_shapes.h"

namespace imp::potentials {
namespace {

class LnCosh final : public Potential {
 public:
  double Value(const Mat2& Kp, const Vec2& xi) const override {
    return Kp(0, 0) * LogCosh(xi(0)) + Kp(1, 1) * LogCosh(xi(1));
  }
  Vec2 Gradient(const Mat2& Kp, const Vec2& xi) const override {
    return Kp * xi.array().tanh().matrix();
  }
  Mat2 Hessian(const Mat2& Kp, const Vec2& xi) const override {
    return Kp * (1.0 - xi.array().tanh().square()).matrix().asDiagonal();
  }
  Vec2 GradientBound(const Mat2& Kp) const override { return Kp.cwiseAbs().rowwise().sum(); }
  double HessianBound(const Mat2& Kp) const override { return Norm2(Kp); }
};

}  // namespace

std::shared_ptr<const Potential> MakeLnCosh(const ConfigNode* params) {
  AllowOnly(params, {});
  return std::make_shared<LnCosh>();
}

}  // namespace imp::potentials
