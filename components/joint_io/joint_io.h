#pragma once
// Joint I/O step: encoder reading → JointState (velocity by numerical differentiation, as in the
// paper, optionally low-pass filtered) and JointCommand → saturated torque (Table 1).
//
// Process (components/joint_io): owns the control clock, period h.
//   publishes JointState every h; subscribes JointCommand; device: encoders and amplifiers.

#include <cstdint>
#include <optional>

#include "imp/config_node.h"
#include "imp/safe_hold.h"
#include "imp/types.h"
#include "joint_io/safety_monitor.h"

namespace imp {

/// What a joint device (real encoders and amplifiers, or the simulated plant) reports.
struct JointReading {
  Vec2 q_rad = Vec2::Zero();
  std::optional<Vec2> qd_rad_s;  ///< Only devices with a velocity sensor (or the ideal plant).
};

/// The joint state of one period: the JointState payload.
struct JointSample {
  double t_s = 0.0;
  Vec2 q_rad = Vec2::Zero();
  Vec2 qd_rad_s = Vec2::Zero();
};

struct JointIoConfig {
  double h_s = 0.0025;                                ///< Control period h [s].
  Vec2 tau_limit_Nm = SafeHoldConfig{}.tau_limit_Nm;  ///< Actuator limits (Table 1).
  double velocity_cutoff_hz = 0.0;  ///< First-order filter on the differentiated velocity; 0: none.
  SafetyConfig safety;              ///< `joint_io.safety`: command checks and safe reaction.
};

/// Reads `joint_io:` (h_s is taken from `timing.h_s` by the caller).
JointIoConfig LoadJointIoConfig(const ConfigNode& section, double h_s);

/// The read and write halves of the joint I/O cycle; allocation-free.
class JointIo {
 public:
  explicit JointIo(const JointIoConfig& config);

  /// Converts a device reading taken at t into a JointSample. Velocity: the device's if it has
  /// one, else the backward difference (q(k) − q(k−1))/h (zero on the first sample).
  JointSample Read(double t_s, const JointReading& reading);
  /// Torque to apply for a commanded τ: each joint saturated to ±limit (Table 1), then moved at
  /// most max_torque_rate_Nm_s × h from the last applied torque (the first write sets the base);
  /// a non-finite command keeps the last applied torque.
  Vec2 Write(const Vec2& tau_cmd_Nm);

  const JointIoConfig& config() const { return config_; }
  /// True if the last Write was cut by the torque-rate limit.
  bool rate_limited() const { return rate_limited_; }
  /// Writes cut by the torque-rate limit so far.
  std::uint64_t rate_limited_count() const { return rate_limited_count_; }

 private:
  JointIoConfig config_;
  double alpha_ = 1.0;  ///< Filter coefficient h/(h + 1/(2π f_c)); 1 means unfiltered.
  bool has_previous_ = false;
  Vec2 q_previous_ = Vec2::Zero();
  Vec2 qd_filtered_ = Vec2::Zero();
  Vec2 tau_applied_ = Vec2::Zero();
  Vec2 max_step_Nm_ = Vec2::Zero();  ///< max_torque_rate_Nm_s × h.
  bool written_ = false, rate_limited_ = false;
  std::uint64_t rate_limited_count_ = 0;
};

}  // namespace imp
