// Pseudo-Huber ("pseudo_huber"): the smooth counterpart of the saturated PD,
//   U_p(ξ) = Σ kp_i δ_i² (√(1 + (ξ_i/δ_i)²) − 1),   ∂U_p/∂ξ_i = kp_i ξ_i / √(1 + (ξ_i/δ_i)²),
// quadratic (stiffness Kp) near ξ = 0, restoring force below kp_i δ_i everywhere, C^∞.
// Sources: P. Charbonnier et al., "Two deterministic half-quadratic regularization algorithms
// for computed imaging", ICIP 1994; R. Hartley and A. Zisserman, Multiple View Geometry (2003),
// App. 6.8; the algebraic sigmoid s/√(1 + s²) is a common smooth saturation of bounded-input
// robot regulators. Parameter: delta_m (> 0), one number or [x, y]; default 0.02 m.

#include "imp/potential.h"
#include "potentials/axis_shapes.h"

namespace imp::potentials {
namespace {

class PseudoHuber final : public Potential {
 public:
  explicit PseudoHuber(const Vec2& delta_m) : delta_(delta_m) {}

  double Value(const Mat2& Kp, const Vec2& xi) const override {
    const Vec2 r = Root(xi);
    return Kp(0, 0) * delta_(0) * delta_(0) * (r(0) - 1.0) +
           Kp(1, 1) * delta_(1) * delta_(1) * (r(1) - 1.0);
  }
  Vec2 Gradient(const Mat2& Kp, const Vec2& xi) const override {
    return Kp * xi.cwiseQuotient(Root(xi));
  }
  Mat2 Hessian(const Mat2& Kp, const Vec2& xi) const override {
    const Vec2 r = Root(xi);
    return Kp * r.cwiseProduct(r).cwiseProduct(r).cwiseInverse().asDiagonal();
  }
  Vec2 GradientBound(const Mat2& Kp) const override { return Kp.cwiseAbs() * delta_; }
  double HessianBound(const Mat2& Kp) const override { return Norm2(Kp); }
  std::string Parameters() const override {
    return "delta_m=[" + std::to_string(delta_(0)) + ", " + std::to_string(delta_(1)) + "]";
  }

 private:
  // √(1 + (ξ_i/δ_i)²) per axis.
  Vec2 Root(const Vec2& xi) const {
    return (1.0 + xi.cwiseQuotient(delta_).array().square()).sqrt().matrix();
  }
  Vec2 delta_;
};

}  // namespace

std::shared_ptr<const Potential> MakePseudoHuber(const ConfigNode* params) {
  AllowOnly(params, {"delta_m"});
  return std::make_shared<PseudoHuber>(
      AxisValues(params, "delta_m", Vec2::Constant(0.02), 0.0, true, kUnbounded));
}

}  // namespace imp::potentials
