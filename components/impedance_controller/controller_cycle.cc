#include "impedance_controller/controller_cycle.h"

#include <string>

#include "imp/safe_hold.h"

namespace imp {
namespace {

bool Refused(InputEvent e) {
  return e == InputEvent::kInvalidJointState || e == InputEvent::kInvalidWrench ||
         e == InputEvent::kInvalidSetpoint;
}

constexpr std::uint64_t kReportedRejections = 20;  // logs stay short under a stream of faults

}  // namespace

ControllerCycle::ControllerCycle(const ControllerCycleConfig& config)
    : config_(config),
      controller_(config.nominal, config.controller),
      guard_(config.controller.guard) {}

ControllerCycleOutput ControllerCycle::Update(const ControllerCycleInput& in) {
  ControllerCycleOutput out;
  rearm_pending_ = rearm_pending_ || in.rearm_requested;
  if (in.wrench_age_periods > 2.0) out.deadline_missed = 1;  // own check: DDS rounds deadlines

  CycleInputs checked;
  checked.joint_seq = in.joint_seq;
  checked.q_rad = in.joint.q_rad;
  checked.qd_rad_s = in.joint.qd_rad_s;
  checked.f_sensor_N = in.f_sensor_N;
  checked.force_in_range = in.force_in_range;
  checked.x_d_m = in.setpoint.x_d_m;
  checked.xd_d_m_s = in.setpoint.xd_d_m_s;
  checked.xdd_d_m_s2 = in.setpoint.xdd_d_m_s2;
  checked.wrench_age_periods = in.wrench_age_periods;
  checked.setpoint_age_periods = in.setpoint_age_periods;
  const InputEvent input_event = guard_.CheckInputs(checked);
  if (Refused(input_event)) {  // never used: no command, joint_io holds
    guard_.Record(input_event);
    out.event = input_event;
    out.report_event = guard_.rejected() <= kReportedRejections;
    out.samples_rejected = 1;
    out.safe_stopped = guard_.safe_stopped();
    return out;
  }

  out.state = controller_.Update({in.joint, in.f_sensor_N, in.setpoint});
  out.event =
      input_event != InputEvent::kNone
          ? input_event
          : guard_.CheckOutcome(out.state.f_e_N, out.state.error.xi, out.state.near_singular);
  out.report_event = out.event != InputEvent::kNone && guard_.rejected() <= kReportedRejections;
  out.started = !answered_;
  answered_ = true;
  const bool was_safe = guard_.safe_stopped();
  if (rearm_pending_ && was_safe) {
    guard_.Rearm();
    out.rearmed = true;
  }
  rearm_pending_ = false;
  out.safe_stopped = guard_.Record(out.event);
  if (out.safe_stopped && !was_safe) {
    out.stopped = true;
    out.stop_reason = guard_.reason();
  }
  out.tau_Nm = out.safe_stopped
                   ? SafeHoldTorque(config_.nominal, config_.hold.damping_Nms_rad,
                                    config_.hold.tau_limit_Nm, in.joint.q_rad, in.joint.qd_rad_s)
                   : out.state.tau_Nm;
  return out;
}

bool ControllerCycle::CheckJointStateSilence(double age_periods) {
  const InputGuardConfig& g = config_.controller.guard;
  // The stale-input rule's own bound: older than max_age_periods for event_limit more cycles.
  if (!answered_ || guard_.safe_stopped() || !(age_periods > g.max_age_periods + g.event_limit)) {
    return false;
  }
  guard_.Trip(InputEvent::kJointStateMissing);
  return true;
}

std::string ControllerRearmReason(double t_s) {
  return "re-armed at t=" + std::to_string(t_s) + " s";
}

std::string ControllerSafeStopReason(double t_s, InputEvent reason) {
  return "safe stop at t=" + std::to_string(t_s) + " s: " + InputEventName(reason);
}

}  // namespace imp
