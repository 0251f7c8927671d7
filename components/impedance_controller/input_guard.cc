#include "impedance_controller/input_guard.h"

#include "imp/config_range.h"

namespace imp {

const char* InputEventName(InputEvent e) {
  switch (e) {
    case InputEvent::kNone:
      return "none";
    case InputEvent::kInvalidJointState:
      return "invalid JointState";
    case InputEvent::kInvalidWrench:
      return "invalid Wrench";
    case InputEvent::kInvalidSetpoint:
      return "invalid CartesianSetpoint";
    case InputEvent::kStaleInput:
      return "stale Wrench or CartesianSetpoint";
    case InputEvent::kForceOutOfRange:
      return "F/T reading beyond the sensor's range";
    case InputEvent::kContactForce:
      return "contact force beyond its bound";
    case InputEvent::kImpedanceError:
      return "impedance error beyond its bound";
    case InputEvent::kNearSingular:
      return "near-singular Jacobian";
    case InputEvent::kJointStateMissing:
      return "JointState missing (joint_io silent)";
  }
  return "?";
}

InputGuardConfig LoadInputGuardConfig(const ConfigNode& n) {
  n.AllowOnly({"max_contact_force_N", "max_impedance_error_m", "max_age_periods", "event_limit",
               "stop_near_singular"});
  InputGuardConfig c;
  c.max_contact_force_N = n.GetDouble("max_contact_force_N", c.max_contact_force_N);
  c.max_impedance_error_m = n.GetDouble("max_impedance_error_m", c.max_impedance_error_m);
  c.max_age_periods = n.GetDouble("max_age_periods", c.max_age_periods);
  c.event_limit = n.GetInt("event_limit", c.event_limit);
  c.stop_near_singular = n.GetBool("stop_near_singular", c.stop_near_singular);
  if (c.max_contact_force_N <= 0) n["max_contact_force_N"].Fail("must be positive");
  if (c.max_impedance_error_m <= 0) n["max_impedance_error_m"].Fail("must be positive");
  if (c.max_age_periods <= 0) n["max_age_periods"].Fail("must be positive");
  if (c.event_limit < 1) n["event_limit"].Fail("must be >= 1");
  CheckRange(n, "max_contact_force_N", c.max_contact_force_N, {0, 1e4, "N"});
  CheckRange(n, "max_impedance_error_m", c.max_impedance_error_m, {0, 10, "m"});
  CheckRange(n, "max_age_periods", c.max_age_periods, {0, 1e6, "periods"});
  CheckRange(n, "event_limit", c.event_limit, {1, 1e6, "events"});
  return c;
}

InputEvent InputGuard::CheckInputs(const CycleInputs& in) {
  if (!in.q_rad.allFinite() || !in.qd_rad_s.allFinite() ||
      (have_seq_ && in.joint_seq < last_seq_)) {
    return InputEvent::kInvalidJointState;
  }
  have_seq_ = true;
  last_seq_ = in.joint_seq;
  if (!in.f_sensor_N.allFinite()) return InputEvent::kInvalidWrench;
  if (!in.x_d_m.allFinite() || !in.xd_d_m_s.allFinite() || !in.xdd_d_m_s2.allFinite()) {
    return InputEvent::kInvalidSetpoint;
  }
  if (in.wrench_age_periods > config_.max_age_periods ||
      in.setpoint_age_periods > config_.max_age_periods) {
    return InputEvent::kStaleInput;
  }
  if (!in.force_in_range) return InputEvent::kForceOutOfRange;
  return InputEvent::kNone;
}

InputEvent InputGuard::CheckOutcome(const Vec2& f_e_N, const Vec2& xi_m, bool near_singular) const {
  if (f_e_N.norm() > config_.max_contact_force_N) return InputEvent::kContactForce;
  if (xi_m.norm() > config_.max_impedance_error_m) return InputEvent::kImpedanceError;
  if (near_singular && config_.stop_near_singular) return InputEvent::kNearSingular;
  return InputEvent::kNone;
}

bool InputGuard::Record(InputEvent e) {
  if (e == InputEvent::kNone) {
    consecutive_ = 0;
    return safe_stopped_;
  }
  ++rejected_;
  if (++consecutive_ >= config_.event_limit && !safe_stopped_) {
    safe_stopped_ = true;
    reason_ = e;
  }
  return safe_stopped_;
}

void InputGuard::Trip(InputEvent reason) {
  if (safe_stopped_) return;
  safe_stopped_ = true;
  reason_ = reason;
}

void InputGuard::Rearm() {
  safe_stopped_ = false;
  reason_ = InputEvent::kNone;
  consecutive_ = 0;
}

}  // namespace imp
