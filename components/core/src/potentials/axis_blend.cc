// Per-axis blend ("blend") of the paper's two potentials (23) and (24):
//   U_p(ξ) = Σ kp_i [w_i ½ ξ_i² + (1 − w_i) ln cosh ξ_i],   0 ≤ w_i ≤ 1,
//   ∂U_p/∂ξ_i = kp_i [w_i ξ_i + (1 − w_i) tanh ξ_i].
// A convex combination of admissible potentials is admissible (Theorem 3.1 asks only for the
// properties), so each task direction gets its own shape: by default w = [0, 1], a bounded
// (Tanh-D) force along the wall normal x and stiff (PD) tracking along the wall, y — the
// direction-dependent stiffness of Cartesian impedance control (e.g. A. Albu-Schäffer et al.,
// "The DLR lightweight robot", Industrial Robot 34(5), 2007). Parameter: quadratic_weight,
// one number or [x, y] in [0, 1].

#include "imp/potential.h"
#include "potentials/axis_shapes.h"

namespace imp::potentials {
namespace {

class AxisBlend final : public Potential {
 public:
  explicit AxisBlend(const Vec2& w) : w_(w) {}

  double Value(const Mat2& Kp, const Vec2& xi) const override {
    double u = 0.0;
    for (int i = 0; i < 2; ++i) {
      u += Kp(i, i) * (w_(i) * 0.5 * xi(i) * xi(i) + (1.0 - w_(i)) * LogCosh(xi(i)));
    }
    return u;
  }
  Vec2 Gradient(const Mat2& Kp, const Vec2& xi) const override {
    const Vec2 shape =
        w_.cwiseProduct(xi) + (Vec2::Ones() - w_).cwiseProduct(xi.array().tanh().matrix());
    return Kp * shape;
  }
  Mat2 Hessian(const Mat2& Kp, const Vec2& xi) const override {
    const Vec2 slope =
        w_ + (Vec2::Ones() - w_).cwiseProduct((1.0 - xi.array().tanh().square()).matrix());
    return Kp * slope.asDiagonal();
  }
  Vec2 GradientBound(const Mat2& Kp) const override {
    const Vec2 k = Kp.cwiseAbs().rowwise().sum();
    return Vec2(w_(0) > 0 ? kUnbounded : k(0), w_(1) > 0 ? kUnbounded : k(1));
  }
  double HessianBound(const Mat2& Kp) const override { return Norm2(Kp); }
  std::string Parameters() const override {
    return "quadratic_weight=[" + std::to_string(w_(0)) + ", " + std::to_string(w_(1)) + "]";
  }

 private:
  Vec2 w_;
};

}  // namespace

std::shared_ptr<const Potential> MakeAxisBlend(const ConfigNode* params) {
  AllowOnly(params, {"quadratic_weight"});
  return std::make_shared<AxisBlend>(
      AxisValues(params, "quadratic_weight", Vec2(0.0, 1.0), 0.0, false, 1.0));
}

}  // namespace imp::potentials
