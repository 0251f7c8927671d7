#pragma once
// The in-process reproduction of the paper's experiment (§4): the five step functions that the
// distributed processes reuse, composed in one loop on simulated time.

#include <functional>

#include "experiment/system_config.h"
#include "imp/metrics.h"

namespace imp {

/// One control period of a run, as every process sees it.
struct CycleRecord {
  double t_s = 0;
  Vec2 q_rad, qd_rad_s;     ///< JointState (measured).
  Vec2 x_m, x_d_m, x_fe_m;  ///< ControllerState.
  Vec2 xi_m, xi_dot_m_s;
  Vec2 f_e_N;       ///< Contact force as the controller saw it (base frame).
  Vec2 f_e_true_N;  ///< Ground truth from the plant.
  Vec2 x_true_m;    ///< Ground truth tool position.
  Vec2 tau_cmd_Nm, tau_applied_Nm;
  double V = 0, V_dot = 0;
  bool near_singular = false;
};

/// Runs `config` with `law` (overriding controller.law) for timing.duration_s. If `on_cycle` is
/// given it is called once per period. Throws imp::Error on invalid configuration only.
RunMetrics RunExperiment(const SystemConfig& config, const Law& law,
                         const std::function<void(const CycleRecord&)>& on_cycle = nullptr);

}  // namespace imp
