#pragma once
// Scoring of a run: L2 norms of the impedance error (29–30), the interaction index J (31), peak
// contact force, peak and RMS joint torque.

#include "imp/types.h"

namespace imp {

/// One scored sample of a run.
struct MetricSample {
  Vec2 xi_m, xi_dot_m_s;  ///< ξ, ξ̇.
  Vec2 x_m;               ///< Tool position.
  Vec2 f_e_N;             ///< Contact force.
  Vec2 tau_Nm;            ///< Applied joint torque.
};

/// Figures of one run.
struct RunMetrics {
  double duration_s = 0;
  double xi_L2_m = 0;        ///< (29)
  double xi_dot_L2_m_s = 0;  ///< (30)
  double f_max_N = 0;        ///< max_t ‖f_e‖.
  Vec2 tau_peak_Nm = Vec2::Zero();
  Vec2 tau_rms_Nm = Vec2::Zero();
  Vec2 x_final_m = Vec2::Zero();
  long samples = 0;
};

/// Accumulates (29)–(30) and the peaks with rectangle-rule integration over the sample period.
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(double h_s) : h_s_(h_s) {}
  void Add(const MetricSample& s);
  RunMetrics Result() const;

 private:
  double h_s_;
  double xi_sq_int_ = 0, xi_dot_sq_int_ = 0;
  Vec2 tau_sq_int_ = Vec2::Zero();
  RunMetrics m_;
};

/// Eq. (31): J = ξᵀξ / x_rᵀx_r + f_eᵀf_e / f_maxᵀf_max with x_r = x_d − x_fe. A zero f_max
/// (no contact in the run) contributes nothing.
double InteractionIndex(const Vec2& xi, const Vec2& x_r, const Vec2& f_e, double f_max_sq);

}  // namespace imp
