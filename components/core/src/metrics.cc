#include "imp/metrics.h"

#include <cmath>

namespace imp {

void MetricsAccumulator::Add(const MetricSample& s) {
  xi_sq_int_ += s.xi_m.squaredNorm() * h_s_;
  xi_dot_sq_int_ += s.xi_dot_m_s.squaredNorm() * h_s_;
  tau_sq_int_ += s.tau_Nm.cwiseAbs2() * h_s_;
  m_.f_max_N = std::max(m_.f_max_N, s.f_e_N.norm());
  m_.tau_peak_Nm = m_.tau_peak_Nm.cwiseMax(s.tau_Nm.cwiseAbs());
  m_.x_final_m = s.x_m;
  ++m_.samples;
}

RunMetrics MetricsAccumulator::Result() const {
  RunMetrics r = m_;
  r.duration_s = static_cast<double>(m_.samples) * h_s_;
  if (r.duration_s > 0) {
    r.xi_L2_m = std::sqrt(xi_sq_int_ / r.duration_s);            // (29)
    r.xi_dot_L2_m_s = std::sqrt(xi_dot_sq_int_ / r.duration_s);  // (30)
    r.tau_rms_Nm = (tau_sq_int_ / r.duration_s).cwiseSqrt();
  }
  return r;
}

double InteractionIndex(const Vec2& xi, const Vec2& x_r, const Vec2& f_e, double f_max_sq) {
  const double tracking = xi.squaredNorm() / x_r.squaredNorm();
  const double force = f_max_sq > 0 ? f_e.squaredNorm() / f_max_sq : 0.0;
  return tracking + force;  // (31)
}

}  // namespace imp
