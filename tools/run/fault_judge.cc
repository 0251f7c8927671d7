#include "run/fault_judge.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "wire/inbound.h"

namespace imp::tools {
namespace {

constexpr double kSettle_s = 1.5;  // tracking after a re-arm is judged once it has settled

struct Reported {
  int mode = -1;
  std::string reason;
  double safe_t_s = NAN;  ///< t of its first "safe stop at t=…"; NaN: none
};

Reported ReportOf(const Observations& seen, const std::string& name) {
  Reported r;
  const auto d = seen.diagnostics.find(name);
  if (d != seen.diagnostics.end()) {
    r.mode = static_cast<int>(d->second.mode);
    r.reason = d->second.reason;
  }
  const auto first = seen.first_safe_stop.find(name);
  if (first != seen.first_safe_stop.end())
    r.safe_t_s = wire::SafeStopTime(first->second).value_or(NAN);
  return r;
}

}  // namespace

FaultVerdict JudgeFault(const Observations& seen, const FaultRecord& fault) {
  FaultVerdict v;
  const Reported joint_io = ReportOf(seen, "joint_io");
  const Reported controller = ReportOf(seen, "impedance_controller");
  const Reported plant = ReportOf(seen, "plant");
  v.joint_io_mode = joint_io.mode;
  v.joint_io_reason = joint_io.reason;
  v.controller_mode = controller.mode;
  v.controller_reason = controller.reason;
  v.plant_mode = plant.mode;
  v.plant_reason = plant.reason;
  // The safe reaction's instant: whichever held first (on a tie: joint_io, the controller, the
  // plant's amplifiers, in that order).
  double safe_t = NAN;
  for (const auto& [name, r] :
       {std::pair{"joint_io", &joint_io}, std::pair{"impedance_controller", &controller},
        std::pair{"plant", &plant}}) {
    if (!std::isnan(r->safe_t_s) && (std::isnan(safe_t) || r->safe_t_s < safe_t)) {
      safe_t = r->safe_t_s;
      v.safe_by = name;
    }
  }

  // Drop: from the fault (or, without one, the first safe stop) until the re-arm (after it the
  // arm follows its task again); |τ| over the whole run.
  const double from = fault.fault_t_s >= 0 ? fault.fault_t_s : safe_t;
  const double until = fault.rearm_t_s >= 0 ? fault.rearm_t_s : INFINITY;
  double y_fault = NAN;
  for (const msg::PlantTruth& p : seen.truth) {
    v.tau_max_Nm[0] = std::max(v.tau_max_Nm[0], std::abs(p.tau_Nm[0]));
    v.tau_max_Nm[1] = std::max(v.tau_max_Nm[1], std::abs(p.tau_Nm[1]));
    if (!(p.t_s >= from) || p.t_s > until) continue;  // also skips all with `from` NaN
    if (std::isnan(y_fault)) y_fault = p.x_m[1];
    v.drop_m = std::max(v.drop_m, y_fault - p.x_m[1]);
  }

  v.fault = fault.fault_t_s >= 0;
  v.fault_at_s = fault.fault_t_s;
  v.fault_window_s = fault.fault_window_s;
  v.safe_after_s = v.fault && !std::isnan(safe_t) ? safe_t - fault.fault_t_s : -1;
  v.rearm_at_s = fault.rearm_t_s;
  v.joint_io_mode_before_rearm = fault.joint_io_mode_before_rearm;
  v.controller_mode_before_rearm = fault.controller_mode_before_rearm;
  const std::string tag = "re-armed at t=";
  // strtod: a malformed reason (any Diagnostics may arrive) yields 0, never an exception.
  if (joint_io.reason.rfind(tag, 0) == 0)
    v.joint_io_rearmed_at_s = std::strtod(joint_io.reason.c_str() + tag.size(), nullptr);
  if (fault.rearm_t_s >= 0) {
    for (const msg::ControllerState& c : seen.states) {
      if (c.t_s >= fault.rearm_t_s + kSettle_s)
        v.xi_max_after_rearm_m = std::max(v.xi_max_after_rearm_m, std::hypot(c.xi_m[0], c.xi_m[1]));
    }
  }
  return v;
}

}  // namespace imp::tools
