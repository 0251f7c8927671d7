#pragma once
// What imp_run receives from the system during one run (SystemMonitor collects it; the fault
// judge and the scoring read it afterwards).

#include <map>
#include <string>
#include <vector>

#include "imp/contract/messages.h"

namespace imp::tools {

/// The streams of one run, as received.
struct Observations {
  std::vector<msg::ControllerState> states;             ///< the first `steps` ControllerStates
  std::map<std::string, msg::Diagnostics> diagnostics;  ///< the latest, per component
  std::map<std::string, std::string> first_safe_stop;   ///< first "safe stop at t=…" reason
  std::vector<msg::PlantTruth> truth;                   ///< the plant's ground truth
  /// imp_run's own Diagnostics about failed observers, as received back: component → reason.
  std::map<std::string, std::string> observer_reports;
};

/// What the fault plan did, in plant time (the t_s of the streams) [s].
struct FaultRecord {
  double fault_t_s = -1;                ///< the fault's instant; < 0: no fault
  std::uint64_t fault_log_ns = 0;       ///< its CLOCK_REALTIME (the recorder's log time)
  double fault_window_s = 0;            ///< its uncertainty (an --at command's duration)
  double rearm_t_s = -1;                ///< when the re-arm was sent; < 0: none
  int joint_io_mode_before_rearm = -1;  ///< Diagnostics mode then (-1: none seen)
  int controller_mode_before_rearm = -1;
};

}  // namespace imp::tools
