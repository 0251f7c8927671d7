// Saturated PD ("sat_pd"): the Huber function per axis, quadratic within δ_i and linear beyond,
//   U_p(ξ) = Σ kp_i h_δ(ξ_i),  h_δ(s) = ½ s² (|s| ≤ δ),  δ (|s| − ½ δ) (|s| > δ),
//   ∂U_p/∂ξ_i = kp_i sat(ξ_i; −δ_i, δ_i),
// so the restoring force never exceeds kp_i δ_i however large the error (e.g. after an impact).
// Sources: P. J. Huber, "Robust estimation of a location parameter", Ann. Math. Statist. 35
// (1964) for the function; saturated PD regulators for robots with bounded inputs, e.g.
// A. Zavala-Río and V. Santibáñez, IEEE Trans. Robotics 23(2), 2007. Parameter: delta_m (> 0),
// one number or [x, y]; default 0.02 m.

#include "imp/potential.h"
#include "potentials/axis_shapes.h"

namespace imp::potentials {
namespace {

class Saturated final : public Potential {
 public:
  explicit Saturated(const Vec2& delta_m) : delta_(delta_m) {}

  double Value(const Mat2& Kp, const Vec2& xi) const override {
    return Kp(0, 0) * Huber(xi(0), delta_(0)) + Kp(1, 1) * Huber(xi(1), delta_(1));
  }
  Vec2 Gradient(const Mat2& Kp, const Vec2& xi) const override {
    return Kp * xi.cwiseMax(-delta_).cwiseMin(delta_);
  }
  Mat2 Hessian(const Mat2& Kp, const Vec2& xi) const override {
    const Vec2 inside((std::abs(xi(0)) < delta_(0)) ? 1.0 : 0.0,
                      (std::abs(xi(1)) < delta_(1)) ? 1.0 : 0.0);
    return Kp * inside.asDiagonal();
  }
  Vec2 GradientBound(const Mat2& Kp) const override { return Kp.cwiseAbs() * delta_; }
  double HessianBound(const Mat2& Kp) const override { return Norm2(Kp); }
  std::string Parameters() const override {
    return "delta_m=[" + std::to_string(delta_(0)) + ", " + std::to_string(delta_(1)) + "]";
  }

 private:
  static double Huber(double s, double d) {
    const double a = std::abs(s);
    return a <= d ? 0.5 * s * s : d * (a - 0.5 * d);
  }
  Vec2 delta_;
};

}  // namespace

std::shared_ptr<const Potential> MakeSaturated(const ConfigNode* params) {
  AllowOnly(params, {"delta_m"});
  return std::make_shared<Saturated>(
      AxisValues(params, "delta_m", Vec2::Constant(0.02), 0.0, true, kUnbounded));
}

}  // namespace imp::potentials
