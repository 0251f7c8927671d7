// A potential added in the test tree exactly as docs/design.md "Adding a potential" says: this
// one file and one registration line (in potential_test.cc). Stiffening quartic:
//   U_p(ξ) = Σ kp_i (½ ξ_i² + ξ_i⁴ / (4 c_i²)),   ∂U_p/∂ξ_i = kp_i (ξ_i + ξ_i³ / c_i²).

#include <cmath>
#include <limits>
#include <memory>

#include "imp/config_node.h"
#include "imp/potential.h"

namespace imp::test {
namespace {

class Quartic final : public Potential {
 public:
  explicit Quartic(double c_m) : c2_(c_m * c_m) {}
  double Value(const Mat2& Kp, const Vec2& xi) const override {
    double u = 0;
    for (int i = 0; i < 2; ++i)
      u += Kp(i, i) * (0.5 * xi(i) * xi(i) + std::pow(xi(i), 4) / (4 * c2_));
    return u;
  }
  Vec2 Gradient(const Mat2& Kp, const Vec2& xi) const override {
    return Kp * (xi + xi.array().cube().matrix() / c2_);
  }
  Vec2 GradientBound(const Mat2&) const override {
    return Vec2::Constant(std::numeric_limits<double>::infinity());
  }
  double HessianBound(const Mat2&) const override {
    return std::numeric_limits<double>::infinity();  // grows without bound
  }

 private:
  double c2_;
};

}  // namespace

std::shared_ptr<const Potential> MakeQuartic(const ConfigNode* params) {
  double c_m = 0.1;
  if (params != nullptr) {
    params->AllowOnly({"c_m"});
    c_m = params->GetDouble("c_m", c_m);
    if (c_m <= 0) (*params)["c_m"].Fail("must be positive");
  }
  return std::make_shared<Quartic>(c_m);
}

}  // namespace imp::test
