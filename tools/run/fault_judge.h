#pragma once
// The verdict on a fault run, from what was received alone (no DDS, no clock): which process
// held the arm and how soon after the fault, how far the tool dropped (plant ground truth), the
// largest torques, and whether the arm tracked again after a re-arm.

#include <array>
#include <string>

#include "run/observations.h"

namespace imp::tools {

/// The fault_* and related fields of imp_run's JSON.
struct FaultVerdict {
  int joint_io_mode = -1;  ///< latest Diagnostics mode (-1: none received)
  std::string joint_io_reason;
  int controller_mode = -1;
  std::string controller_reason;
  int plant_mode = -1;  ///< the plant's amplifiers: safe stop once their command watchdog braked
  std::string plant_reason;
  /// "joint_io", "impedance_controller" or "plant": whichever reported its safe stop first; ""
  /// none.
  std::string safe_by;
  /// Largest fall of the tool's y [m] from the fault (without one, the first safe stop) until
  /// the re-arm; 0 if neither happened.
  double drop_m = 0;
  std::array<double, 2> tau_max_Nm{};  ///< largest |τ| the plant applied over the run [N·m]
  bool fault = false;                  ///< a fault was injected: the fields below mean something
  double fault_at_s = -1, fault_window_s = 0;
  double safe_after_s = -1;  ///< safe stop's t − the fault's; -1: no safe stop
  double rearm_at_s = -1;    ///< plant time of the re-arm; -1: none
  int joint_io_mode_before_rearm = -1, controller_mode_before_rearm = -1;
  double joint_io_rearmed_at_s = -1;  ///< t of joint_io's "re-armed at t=…"; -1: not re-armed
  double xi_max_after_rearm_m = -1;   ///< largest ‖ξ‖ from 1.5 s after the re-arm; -1: none
};

/// Judges `seen` with what the plan did (`fault`).
FaultVerdict JudgeFault(const Observations& seen, const FaultRecord& fault);

}  // namespace imp::tools
