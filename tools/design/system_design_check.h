#pragma once
// imp_design check over the whole system file: the controller's design check (imp/design_check.h)
// with what only the whole system knows — the wall's stiffness (the loop in contact), how
// joint_io gets the velocity (the plant's encoder, the velocity filter), the arm's task-space
// mass at the contact — and the peak torque the law demands on the paper's trajectory against
// Table 1 (an in-process run, sim/experiment).

#include <vector>

#include "experiment/system_config.h"
#include "imp/design_check.h"

namespace imp::tools {

/// The setup of `config`: its law, gains and h; the wall's stiffness k_e n nᵀ; the nominal arm's
/// task mobility J M⁻¹ Jᵀ at every sampled pose of the trajectory beyond the wall (the loop in
/// contact depends on it strongly: 1/0.6 to 1/30 kg⁻¹ along the paper's wall normal); the
/// velocity differenced unless the plant's encoder reports it; joint_io's velocity cutoff.
DesignCheckSetup SystemDesignSetup(const SystemConfig& config);

/// "peak_torque": the largest |τ_i| the law commands over the run of `config` (before joint_io's
/// saturation), relative to the limit τ_i of Table 1; passes below 1.
CheckRow PeakTorqueRow(const SystemConfig& config);

/// CheckDesign(SystemDesignSetup(config)) and the peak-torque row.
std::vector<CheckRow> CheckSystemDesign(const SystemConfig& config);

}  // namespace imp::tools
