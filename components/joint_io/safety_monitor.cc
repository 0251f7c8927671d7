#include "joint_io/safety_monitor.h"

#include <cmath>

#include "imp/config_range.h"
#include "imp/safe_hold.h"

namespace imp {

const char* SafetyEventName(SafetyEvent e) {
  switch (e) {
    case SafetyEvent::kNone:
      return "none";
    case SafetyEvent::kNonFinite:
      return "non-finite torque command";
    case SafetyEvent::kOutOfRange:
      return "torque command out of range";
    case SafetyEvent::kStale:
      return "stale command";
    case SafetyEvent::kSequenceBackwards:
      return "command sequence went backwards";
    case SafetyEvent::kWrongSource:
      return "command from an unexpected source";
    case SafetyEvent::kMissed:
      return "commands missed their deadline";
    case SafetyEvent::kLivelinessLost:
      return "controller liveliness lost";
    case SafetyEvent::kDeviceLost:
      return "encoder stream lost (no new device sample)";
    case SafetyEvent::kConflictingAnswers:
      return "conflicting answers (two JointCommands for one JointState)";
    case SafetyEvent::kDeviceFault:
      return "device fault";
  }
  return "?";
}

SafetyConfig LoadSafetyConfig(const ConfigNode& n) {
  n.AllowOnly({"out_of_range_factor", "max_age_periods", "controller_source", "missed_limit",
               "device_lost_periods", "damping_Nms_rad", "max_torque_rate_Nm_s"});
  SafetyConfig c;
  c.out_of_range_factor = n.GetDouble("out_of_range_factor", c.out_of_range_factor);
  if (c.out_of_range_factor < 1.0) n["out_of_range_factor"].Fail("must be >= 1");
  c.max_age_periods = n.GetDouble("max_age_periods", c.max_age_periods);
  if (!(c.max_age_periods > 0 && c.max_age_periods <= 1e6)) {
    n["max_age_periods"].Fail("must be in (0, 1e6] periods");
  }
  c.controller_source = n.GetString("controller_source", c.controller_source);
  c.missed_limit = n.GetInt("missed_limit", c.missed_limit);
  if (c.missed_limit < 1) n["missed_limit"].Fail("must be >= 1");
  c.device_lost_periods = n.GetInt("device_lost_periods", c.device_lost_periods);
  if (c.device_lost_periods < 2 || c.device_lost_periods > 400)
    n["device_lost_periods"].Fail("must be in [2, 400] periods");
  c.damping_Nms_rad = LoadHoldDamping(n, c.damping_Nms_rad);
  c.max_torque_rate_Nm_s = n.GetVec2("max_torque_rate_Nm_s", c.max_torque_rate_Nm_s);
  if (!(c.max_torque_rate_Nm_s.array() > 0).all() || !c.max_torque_rate_Nm_s.allFinite())
    n["max_torque_rate_Nm_s"].Fail("must be positive and finite [N·m/s per joint]");
  CheckRange(n, "out_of_range_factor", c.out_of_range_factor, {1, 1000, "x tau_limit_Nm"});
  CheckRange(n, "missed_limit", c.missed_limit, {1, 1e6, "periods"});
  CheckRange(n, "damping_Nms_rad", c.damping_Nms_rad, {0, 1e4, "N·m·s/rad"});
  CheckRange(n, "max_torque_rate_Nm_s", c.max_torque_rate_Nm_s, {0, 1e8, "N·m/s"});
  return c;
}

SafetyMonitor::SafetyMonitor(const SafetyConfig& config, const TwoLinkParameters& nominal,
                             const Vec2& tau_limit_Nm, double h_s)
    : config_(config),
      nominal_(nominal),
      tau_limit_Nm_(tau_limit_Nm),
      max_age_ns_(static_cast<std::uint64_t>(config.max_age_periods * h_s * 1e9)) {}

SafetyEvent SafetyMonitor::Check(const CommandView& c, std::uint64_t seq, std::uint64_t stamp_ns,
                                 std::uint64_t now_ns) const {
  if (c.source != nullptr && *c.source != config_.controller_source)
    return SafetyEvent::kWrongSource;
  if (!c.tau_Nm.allFinite()) return SafetyEvent::kNonFinite;
  if ((c.tau_Nm.cwiseAbs().array() > config_.out_of_range_factor * tau_limit_Nm_.array()).any()) {
    return SafetyEvent::kOutOfRange;
  }
  if (used_any_ && c.answered_seq < last_used_seq_) return SafetyEvent::kSequenceBackwards;
  if (c.answered_seq != seq || c.answered_stamp_ns != stamp_ns ||
      (now_ns != 0 && now_ns - c.answered_stamp_ns > max_age_ns_)) {
    return SafetyEvent::kStale;
  }
  return SafetyEvent::kNone;
}

bool SafetyMonitor::Record(SafetyEvent e, std::uint64_t seq) {
  if (e == SafetyEvent::kNone) {
    consecutive_ = 0;
    last_used_seq_ = seq;
    used_any_ = true;
    return safe_stopped_;
  }
  (e == SafetyEvent::kMissed ? missed_ : rejected_) += 1;
  if (++consecutive_ >= config_.missed_limit && !safe_stopped_) {
    safe_stopped_ = true;
    reason_ = e;
  }
  return safe_stopped_;
}

Vec2 SafetyMonitor::SafeTorque(const Vec2& q_rad, const Vec2& qd_rad_s) const {
  return SafeHoldTorque(nominal_, config_.damping_Nms_rad, tau_limit_Nm_, q_rad, qd_rad_s);
}

void SafetyMonitor::Trip(SafetyEvent reason) {
  if (safe_stopped_) return;
  safe_stopped_ = true;
  reason_ = reason;
}

void SafetyMonitor::Rearm() {
  safe_stopped_ = false;
  reason_ = SafetyEvent::kNone;
  consecutive_ = 0;
}

}  // namespace imp
