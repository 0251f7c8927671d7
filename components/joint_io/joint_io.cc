#include "joint_io/joint_io.h"

#include <cmath>

#include "imp/config_range.h"
#include "imp/error.h"
#include "imp/safe_hold.h"

namespace imp {

JointIoConfig LoadJointIoConfig(const ConfigNode& n, double h_s) {
  n.AllowOnly(
      {"tau_limit_Nm", "velocity_cutoff_hz", "safety", "device"});  // device: process_config.h
  JointIoConfig c;
  c.h_s = h_s;
  c.tau_limit_Nm = LoadTorqueLimits(n, c.tau_limit_Nm);
  c.velocity_cutoff_hz = n.GetDouble("velocity_cutoff_hz", c.velocity_cutoff_hz);
  if (c.velocity_cutoff_hz < 0)
    n["velocity_cutoff_hz"].Fail("must be >= 0 (0 disables the filter)");
  // A discrete filter at period h cuts off below the Nyquist frequency 1/(2h).
  CheckRange(n, "velocity_cutoff_hz", c.velocity_cutoff_hz, {0, 0.5 / h_s, "Hz (Nyquist)"});
  if (n.Has("safety")) c.safety = LoadSafetyConfig(n["safety"]);
  return c;
}

JointIo::JointIo(const JointIoConfig& config)
    : config_(config), max_step_Nm_(config.safety.max_torque_rate_Nm_s * config.h_s) {
  ThrowUnless(config.h_s > 0, "joint_io: h_s must be positive");
  if (config.velocity_cutoff_hz > 0) {
    alpha_ = config.h_s / (config.h_s + 1.0 / (2.0 * M_PI * config.velocity_cutoff_hz));
  }
}

JointSample JointIo::Read(double t_s, const JointReading& reading) {
  JointSample s;
  s.t_s = t_s;
  s.q_rad = reading.q_rad;
  if (reading.qd_rad_s) {
    s.qd_rad_s = *reading.qd_rad_s;
  } else {
    const Vec2 difference =
        has_previous_ ? Vec2((reading.q_rad - q_previous_) / config_.h_s) : Vec2::Zero();
    qd_filtered_ += alpha_ * (difference - qd_filtered_);
    s.qd_rad_s = qd_filtered_;
  }
  q_previous_ = reading.q_rad;
  has_previous_ = true;
  return s;
}

Vec2 JointIo::Write(const Vec2& tau_cmd_Nm) {
  rate_limited_ = false;
  if (!tau_cmd_Nm.allFinite()) return tau_applied_;
  const Vec2 saturated = tau_cmd_Nm.cwiseMax(-config_.tau_limit_Nm).cwiseMin(config_.tau_limit_Nm);
  if (!written_) {
    written_ = true;
    tau_applied_ = saturated;
    return tau_applied_;
  }
  const Vec2 limited =
      saturated.cwiseMax(tau_applied_ - max_step_Nm_).cwiseMin(tau_applied_ + max_step_Nm_);
  if (limited != saturated) {
    rate_limited_ = true;
    ++rate_limited_count_;
  }
  tau_applied_ = limited;
  return tau_applied_;
}

}  // namespace imp
