#pragma once
// Scoring of a run from its ControllerState stream alone, exactly as the in-process
// reproduction scores it: samples in the order of the JointState they answered, τ through
// joint_io's saturation (Table 1). Shared by imp_run (live) and imp_report (recordings).

#include <cstdint>
#include <vector>

#include "experiment/system_config.h"
#include "imp/contract/messages.h"
#include "imp/metrics.h"

namespace imp::tools {

/// One scored period: what the figures plot, with τ as joint_io applies it [N·m] and the
/// interaction index J of eq. (31).
struct ScoredSample {
  double t_s = 0;
  Vec2 x_m, x_d_m, x_fe_m, xi_m, xi_dot_m_s, f_e_N, tau_Nm;
  double J = 0;
  double V = 0, V_dot = 0;  ///< Lyapunov function (17) and its derivative (20), as published.
  std::uint64_t answered_seq = 0;  ///< The JointState it answered.
  unsigned mode = 0;
};

/// A scored run: its figures (29–31) and, if asked for, its time series.
struct ScoredRun {
  RunMetrics metrics;
  std::vector<ScoredSample> series;
};

/// Sorts `states` by answered_seq and scores them with the period `config.h_s` and the torque
/// limits of `config.joint_io`. With `keep_series` the per-period samples are returned too.
ScoredRun ScoreControllerStates(const SystemConfig& config,
                                std::vector<msg::ControllerState> states, bool keep_series);

}  // namespace imp::tools
