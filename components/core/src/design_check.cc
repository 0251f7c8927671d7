#include "imp/design_check.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "imp/error.h"
#include "imp/force_filter.h"

namespace imp {
namespace {

std::string Show(const Mat2& m) {
  std::ostringstream s;
  s << "[[" << m(0, 0) << ", " << m(0, 1) << "], [" << m(1, 0) << ", " << m(1, 1) << "]]";
  return s.str();
}

// The reason `m` is not diagonal positive definite, or "" if it is.
std::string DiagonalPositiveProblem(const Mat2& m) {
  if (!m.allFinite()) return " = " + Show(m) + ": values must be finite";
  if (m(0, 1) != 0.0 || m(1, 0) != 0.0) return " = " + Show(m) + ": must be diagonal";
  if (m(0, 0) <= 0.0 || m(1, 1) <= 0.0) {
    return " = " + Show(m) + ": must be positive definite (diagonal > 0)";
  }
  return "";
}

}  // namespace

DesignViolation FindDesignViolation(const Law& law, const ImpedanceGains& g) {
  std::vector<std::pair<const char*, const Mat2*>> required = {
      {"Md", &g.Md}, {"Bd", &g.Bd}, {"Kd", &g.Kd}};
  if (law.potential) required.insert(required.end(), {{"Kp", &g.Kp}, {"Kv", &g.Kv}});
  for (const auto& [name, m] : required) {
    const std::string problem = DiagonalPositiveProblem(*m);
    if (!problem.empty()) return {name, problem};
  }
  if (!law.potential) return {};
  const double kv_min = g.Kv.diagonal().minCoeff();
  const double md_max = g.Md.diagonal().maxCoeff();
  if (!(kv_min > md_max)) {
    std::ostringstream s;
    s << ": lambda_min(Kv) = " << kv_min << " must exceed lambda_max(Md) = " << md_max
      << " (eq. 33, Theorem 3.1)";
    return {"Kv", s.str()};
  }
  return {};
}

namespace {

std::string Point(const Vec2& xi) {
  std::ostringstream s;
  s << "at xi = (" << xi(0) << ", " << xi(1) << ") m";
  return s.str();
}

// Rows that hold when value > 0.
CheckRow Positive(const char* name, const char* condition, double value, std::string note) {
  return {name, condition, value, 0.0, value, value > 0.0, std::move(note)};
}
// Rows that hold when value < limit.
CheckRow Below(const char* name, const char* condition, double value, double limit,
               std::string note) {
  return {name, condition, value, limit, 1.0 - value / limit, value < limit, std::move(note)};
}

// The potential's rows over the ball of radius R (kCheckRadii × kCheckDirections samples).
void PotentialRows(const Potential& U, const Mat2& Kp, double R, std::vector<CheckRow>* rows) {
  const double k = std::max(Eigen::JacobiSVD<Mat2>(Kp).singularValues()(0), 1e-300);
  const double u0 = std::abs(U.Value(Kp, Vec2::Zero()));
  const double g0 = U.Gradient(Kp, Vec2::Zero()).norm();
  rows->push_back(Below("potential_zero", "U_p(0) = 0", u0, 1e-12 * k * R * R + 1e-300, ""));
  rows->push_back(Below("gradient_zero", "grad U_p(0) = 0", g0, 1e-12 * k * R + 1e-300, ""));
  double min_u = INFINITY, min_out = INFINITY, max_err = 0, max_g = 0, max_h = 0;
  Vec2 at_u = Vec2::Zero(), at_out = at_u, at_err = at_u, at_g = at_u, at_h = at_u;
  const Vec2 g_bound = U.GradientBound(Kp);
  const double h_bound = U.HessianBound(Kp);
  for (int j = 0; j < kCheckRadii; ++j) {
    const double r = R * std::pow(10.0, -6.0 + 6.0 * j / (kCheckRadii - 1));
    for (int m = 0; m < kCheckDirections; ++m) {
      const double th = 2.0 * M_PI * m / kCheckDirections;
      const Vec2 xi = r * Vec2(std::cos(th), std::sin(th));
      const Vec2 grad = U.Gradient(Kp, xi);
      const double u = U.Value(Kp, xi) / (r * r), out = xi.dot(grad) / (r * r);
      if (u < min_u) min_u = u, at_u = xi;
      if (out < min_out) min_out = out, at_out = xi;
      // ∇U_p against U_p: U_p(ξ) − U_p(0) = ∫₀¹ ξᵀ∇U_p(sξ) ds (Simpson, 64 panels).
      constexpr int kPanels = 64;
      double integral = 0;
      for (int p = 0; p <= kPanels; ++p) {
        const double w = (p == 0 || p == kPanels) ? 1.0 : (p % 2 == 1 ? 4.0 : 2.0);
        integral += w * xi.dot(U.Gradient(Kp, (static_cast<double>(p) / kPanels) * xi));
      }
      integral /= 3.0 * kPanels;
      const double rise = U.Value(Kp, xi) - U.Value(Kp, Vec2::Zero());
      const double scale = std::abs(rise) + std::abs(integral) + r * grad.norm() + 1e-300;
      const double err = std::abs(integral - rise) / scale;
      if (err > max_err) max_err = err, at_err = xi;
      for (int i = 0; i < 2; ++i) {
        const double ratio = std::isinf(g_bound(i)) ? 0.0 : std::abs(grad(i)) / g_bound(i);
        if (ratio > max_g) max_g = ratio, at_g = xi;
      }
      const double h = Eigen::JacobiSVD<Mat2>(U.Hessian(Kp, xi)).singularValues()(0) / h_bound;
      if (h > max_h) max_h = h, at_h = xi;
    }
  }
  rows->push_back(Positive("potential_positive", "U_p(xi)/|xi|^2 > 0 for 0 < |xi| <= R", min_u,
                           "min " + Point(at_u)));
  rows->push_back(Positive("gradient_outward", "xi^T grad U_p(xi)/|xi|^2 > 0 for 0 < |xi| <= R",
                           min_out, "min " + Point(at_out)));
  rows->push_back(Below("gradient_consistent", "grad U_p is the gradient of U_p (relative error)",
                        max_err, 1e-2, "max " + Point(at_err)));
  rows->push_back(Below("gradient_bound", "|dU_p/dxi_i| / declared bound <= 1", max_g, 1.0 + 1e-9,
                        "max " + Point(at_g)));
  rows->push_back(Below("hessian_bound", "||Hessian U_p|| / declared bound <= 1", max_h, 1.0 + 1e-6,
                        "max " + Point(at_h)));
}

}  // namespace

std::vector<CheckRow> CheckDesign(const DesignCheckSetup& setup) {
  const Law& law = setup.law;
  const ImpedanceGains& g = setup.gains;
  std::vector<CheckRow> rows;
  if (law.potential) PotentialRows(*law.potential, g.Kp, setup.task_radius_m, &rows);

  // Gains: diagonal positive definite (the filter (8) and the law), then (33).
  DesignViolation v = FindDesignViolation(law, g);
  const bool eq33_broken = v.gain != nullptr && v.problem.find("eq. 33") != std::string::npos;
  const bool gains_ok = v.gain == nullptr || eq33_broken;
  rows.push_back({"gains_positive", "Kp, Kv, Md, Bd, Kd diagonal positive definite",
                  gains_ok ? 1.0 : 0.0, 1.0, gains_ok ? 0.0 : -1.0, gains_ok,
                  gains_ok ? "" : std::string(v.gain) + v.problem});
  if (law.potential) {
    const double kv_min = g.Kv.diagonal().minCoeff(), md_max = g.Md.diagonal().maxCoeff();
    rows.push_back({"eq33", "lambda_min(Kv) > lambda_max(Md) (33)", kv_min, md_max,
                    kv_min / md_max - 1.0, kv_min > md_max, ""});
  }
  if (!gains_ok) {
    for (const char* name : {"filter_stable", "sampled_radius", "sampled_h_max"}) {
      rows.push_back({name, "", NAN, NAN, NAN, false, "not evaluated: gains invalid"});
    }
    return rows;
  }

  // The filter (8) at h: continuous poles in the left half-plane (m, b, k > 0 above) and the
  // discrete Φ of (46–47) inside the unit circle.
  double rho_filter = 0;
  for (int i = 0; i < 2; ++i) {
    const DiscreteFilterAxis a =
        DiscretizeFilterAxis(g.Md(i, i), g.Bd(i, i), g.Kd(i, i), setup.loop.h_s);
    rho_filter =
        std::max(rho_filter, Eigen::EigenSolver<Mat2>(a.Phi).eigenvalues().cwiseAbs().maxCoeff());
  }
  rows.push_back(Below("filter_stable", "force filter (8), (46): spectral radius of Phi < 1",
                       rho_filter, 1.0, ""));

  // The sampled loop, in free space and (if the wall is given) in contact: the worse counts.
  const Mat2 H = law.potential ? law.potential->Hessian(g.Kp, Vec2::Zero()) : Mat2::Zero();
  SampledLoopModel free_space = setup.loop;
  free_space.contact_stiffness_N_m.setZero();
  free_space.contact_damping_Ns_m.setZero();
  std::vector<std::pair<std::string, SampledLoopModel>> cases = {{"free space", free_space}};
  if (!setup.loop.contact_stiffness_N_m.isZero()) {
    for (const ContactPose& p : setup.contact_poses) {
      SampledLoopModel m = setup.loop;
      m.task_mobility_1_kg = p.task_mobility_1_kg;
      m.friction_plant_1_s = p.friction_plant_1_s;
      m.friction_compensation_1_s = p.friction_compensation_1_s;
      m.contact_damping_Ns_m = p.contact_damping_Ns_m;
      if (!p.in_contact) m.contact_stiffness_N_m.setZero(), m.contact_damping_Ns_m.setZero();
      std::ostringstream name;
      name << (p.in_contact ? "in contact" : "free") << " at t = " << p.t_s << " s";
      cases.push_back({name.str(), m});
    }
  }
  double rho = -1, h_max = INFINITY;
  std::string rho_case, h_case;
  for (const auto& [name, model] : cases) {
    const double r = SampledLoopRadius(law, g, H, model);
    const double hm = LargestStablePeriod(law, g, H, model);
    if (r > rho) rho = r, rho_case = name;
    if (hm < h_max) h_max = hm, h_case = name;
  }
  rows.push_back(Below("sampled_radius", "sampled-data loop at h (ZOH, linearised): radius < 1",
                       rho, 1.0, rho_case));
  std::ostringstream hn;
  hn << h_case << "; h = " << setup.loop.h_s << " s";
  rows.push_back({"sampled_h_max", "largest stable h of that loop > h", h_max, setup.loop.h_s,
                  h_max / setup.loop.h_s - 1.0, h_max > setup.loop.h_s, hn.str()});
  return rows;
}

std::string FailedRows(const std::vector<CheckRow>& rows) {
  std::ostringstream s;
  for (const CheckRow& r : rows) {
    if (r.pass) continue;
    s << (s.tellp() > 0 ? "; " : "") << r.name << ": " << r.condition << " (value " << r.value
      << ", limit " << r.limit << (r.note.empty() ? "" : ", " + r.note) << ")";
  }
  return s.str();
}

void CheckImpedanceDesign(const Law& law, const ImpedanceGains& g, const std::string& where) {
  const DesignViolation v = FindDesignViolation(law, g);
  if (v.gain != nullptr) throw Error(where + "." + v.gain + v.problem);
}

}  // namespace imp
