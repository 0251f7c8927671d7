#pragma once
// imp_design check over the whole system file: the controller's design check (imp/design_check.h)
// with what only the whole system knows — the wall (the loop in contact), how joint_io gets the
// velocity (the plant's encoder, the velocity filter), the friction the controller compensates,
// and where the arm really is on its path — and the peak torque the law demands on the paper's
// trajectory against Table 1. Both come from one in-process run of the configuration
// (sim/experiment).

#include <vector>

#include "experiment/experiment.h"
#include "imp/design_check.h"

namespace imp::tools {

/// The arm's measured state at one instant of a run: an operating point of the sampled loop.
struct RunState {
  double t_s = 0;
  Vec2 q_rad = Vec2::Zero(), qd_rad_s = Vec2::Zero();
  bool in_contact = false;  ///< The plant's contact force was non-zero.
};

/// What the check takes from the in-process run of a configuration at its h.
struct ConfigurationRun {
  std::vector<RunState> states;         ///< At 41 instants over the trajectory, t = 0 to t_f.
  Vec2 tau_cmd_peak_Nm = Vec2::Zero();  ///< Largest |τ_i| commanded (before saturation).
};

/// Collects a ConfigurationRun from the cycles of RunExperiment (pass Add as its on_cycle).
class ConfigurationRunRecorder {
 public:
  explicit ConfigurationRunRecorder(const SystemConfig& config);
  void Add(const CycleRecord& r);
  const ConfigurationRun& run() const { return run_; }

 private:
  std::vector<long> sample_at_;  ///< Cycle indices of the 41 instants.
  double h_s_;
  ConfigurationRun run_;
};

/// Runs `config` with its law and records it.
ConfigurationRun RunConfiguration(const SystemConfig& config);

/// The setup of `config`: its law, gains and h; the wall's stiffness k_e n nᵀ; at every state
/// of `run` the nominal arm's task mobility J M⁻¹ Jᵀ (1/0.6 to 1/30 kg⁻¹ along the paper's wall
/// normal), the joint friction's slope at the state's velocity (plant and compensation) and,
/// in contact, the wall's damping and friction slope; the velocity differenced unless the
/// plant's encoder reports it; joint_io's velocity cutoff.
DesignCheckSetup SystemDesignSetup(const SystemConfig& config, const ConfigurationRun& run);

/// "peak_torque": the largest |τ_i| the law commands over the run (before joint_io's
/// saturation), relative to the limit τ_i of Table 1; passes below 1.
CheckRow PeakTorqueRow(const SystemConfig& config, const ConfigurationRun& run);

/// CheckDesign(SystemDesignSetup(config, run)) and the peak-torque row.
std::vector<CheckRow> CheckSystemDesign(const SystemConfig& config, const ConfigurationRun& run);
/// The same after RunConfiguration(config).
std::vector<CheckRow> CheckSystemDesign(const SystemConfig& config);

}  // namespace imp::tools
