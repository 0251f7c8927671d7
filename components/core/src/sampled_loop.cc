#include "imp/sampled_loop.h"

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "imp/force_filter.h"

namespace imp {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Slots of 2-vectors in the state.
enum Slot { kX = 0, kV = 1, kXf = 2, kVf = 3, kXprev = 4, kW = 5 };

// Advances one period; linear in `s`, so SampledLoopMatrix takes its columns.
class LoopStep {
 public:
  LoopStep(const Law& law, const ImpedanceGains& g, const Mat2& H, const SampledLoopModel& m)
      : law_(law), g_(g), H_(H), m_(m) {
    for (int i = 0; i < 2; ++i) {
      filter_[i] = DiscretizeFilterAxis(g.Md(i, i), g.Bd(i, i), g.Kd(i, i), m.h_s);
    }
    // The arm over one period, d/dt [x; v] = [[0, I], [−Λ⁻¹K_e, −P − Λ⁻¹B_e]] [x; v] + [0; I] u
    // with u = a_k + Λ⁻¹ f_k + C v̂_k held: [[Φ, Γ], [0, I]] = exp([[A, G], [0, 0]] h).
    Eigen::Matrix<double, 6, 6> aug = Eigen::Matrix<double, 6, 6>::Zero();
    aug.block<2, 2>(0, 2).setIdentity();
    aug.block<2, 2>(2, 0) = -m.task_mobility_1_kg * m.contact_stiffness_N_m;
    aug.block<2, 2>(2, 2) = -m.friction_plant_1_s - m.task_mobility_1_kg * m.contact_damping_Ns_m;
    aug.block<2, 2>(2, 4).setIdentity();
    const Eigen::Matrix<double, 6, 6> e = (aug * m.h_s).exp();
    arm_phi_ = e.block<4, 4>(0, 0);
    arm_gamma_ = e.block<4, 2>(0, 4);
    alpha_ = m.velocity_cutoff_hz > 0 ? m.h_s / (m.h_s + 1.0 / (2.0 * M_PI * m.velocity_cutoff_hz))
                                      : 1.0;
  }

  int size() const { return 2 * (m_.velocity_differenced ? 6 : 4); }

  VectorXd operator()(const VectorXd& s) const {
    const auto at = [&](Slot k) -> Vec2 { return s.segment<2>(2 * k); };
    const Vec2 x = at(kX), v = at(kV), xf = at(kXf), vf = at(kVf);
    const Vec2 f = m_.contact_stiffness_N_m * x + m_.contact_damping_Ns_m * v;  // (6), deviation
    Vec2 v_hat = v, w = Vec2::Zero();
    if (m_.velocity_differenced) {
      const Vec2 difference = (x - at(kXprev)) / m_.h_s;
      w = at(kW) + alpha_ * (difference - at(kW));
      v_hat = w;
    }
    Vec2 a;
    if (law_.potential) {  // (18) linearised: ξ = −x − x_f, ξ̇ = −v̂ − ẋ_f
      const Vec2 xdd_fe = g_.Md.inverse() * (f - g_.Bd * vf - g_.Kd * xf);
      a = -xdd_fe + g_.Md.inverse() * (H_ * (-x - xf) + g_.Kv * (-v_hat - vf));
    } else {  // (25): x̃ = −x, ẋ̃ = −v̂
      a = g_.Md.inverse() * (-g_.Kd * x - g_.Bd * v_hat - f);
    }
    VectorXd n = VectorXd::Zero(s.size());
    const Vec2 u = a + m_.task_mobility_1_kg * f + m_.friction_compensation_1_s * v_hat;
    Eigen::Vector4d arm;
    arm << x, v;
    arm = arm_phi_ * arm + arm_gamma_ * u;
    n.segment<2>(2 * kX) = arm.head<2>();
    n.segment<2>(2 * kV) = arm.tail<2>();
    for (int i = 0; i < 2; ++i) {
      const Vec2 z = filter_[i].Phi * Vec2(xf(i), vf(i)) + filter_[i].Gamma * f(i);  // (46)
      n(2 * kXf + i) = z(0);
      n(2 * kVf + i) = z(1);
    }
    if (m_.velocity_differenced) {
      n.segment<2>(2 * kXprev) = x;
      n.segment<2>(2 * kW) = w;
    }
    return n;
  }

 private:
  const Law& law_;
  const ImpedanceGains& g_;
  Mat2 H_;
  SampledLoopModel m_;
  DiscreteFilterAxis filter_[2];
  Eigen::Matrix4d arm_phi_;
  Eigen::Matrix<double, 4, 2> arm_gamma_;
  double alpha_ = 1.0;
};

}  // namespace

MatrixXd SampledLoopMatrix(const Law& law, const ImpedanceGains& gains, const Mat2& hessian,
                           const SampledLoopModel& model) {
  const LoopStep step(law, gains, hessian, model);
  MatrixXd A(step.size(), step.size());
  for (int j = 0; j < step.size(); ++j) A.col(j) = step(VectorXd::Unit(step.size(), j));
  return A;
}

double SampledLoopRadius(const Law& law, const ImpedanceGains& gains, const Mat2& hessian,
                         const SampledLoopModel& model) {
  const MatrixXd A = SampledLoopMatrix(law, gains, hessian, model);
  return Eigen::EigenSolver<MatrixXd>(A, false).eigenvalues().cwiseAbs().maxCoeff();
}

double LargestStablePeriod(const Law& law, const ImpedanceGains& gains, const Mat2& hessian,
                           SampledLoopModel model) {
  const auto stable = [&](double h) {
    model.h_s = h;
    return SampledLoopRadius(law, gains, hessian, model) < 1.0;
  };
  constexpr double kFirst_s = 1e-5;
  if (!stable(kFirst_s)) return 0.0;
  double lo = kFirst_s, hi = 0;
  for (double h = kFirst_s; h <= 1.0; h *= 1.02) {
    if (!stable(h)) {
      hi = h;
      break;
    }
    lo = h;
  }
  if (hi == 0) return 1.0;
  while (hi - lo > 1e-6 * lo) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace imp
