#pragma once
// joint_io's last line of defence (DESIGN §7): every JointCommand is checked before use; missed
// or invalid commands move the arm to a safe reaction that holds a vertical arm — gravity
// compensation on the nominal model with joint damping — and motion resumes only on re-arm.

#include <cstdint>
#include <string>

#include "imp/arm_model.h"
#include "imp/config_node.h"
#include "imp/safe_hold.h"
#include "imp/types.h"

namespace imp {

/// Why a command was refused or the arm was stopped.
enum class SafetyEvent {
  kNone,
  kNonFinite,          ///< NaN or Inf torque.
  kOutOfRange,         ///< |τ| beyond out_of_range_factor × the actuator limit.
  kStale,              ///< Answers an old JointState (stamp older than max_age).
  kSequenceBackwards,  ///< answered_seq lower than one already used.
  kWrongSource,        ///< Not from the configured controller.
  kMissed,             ///< No command within the period.
  kLivelinessLost,     ///< The controller's JointCommand writer lost its liveliness.
  kDeviceLost,   ///< No new encoder sample for device_lost_periods (device stream lost/stale).
  kDeviceFault,  ///< The device reports a fault (e-stop, amplifier, encoder, link).
  kConflictingAnswers,  ///< Two different JointCommands answered one JointState: neither used.
};
const char* SafetyEventName(SafetyEvent e);

struct SafetyConfig {
  double out_of_range_factor = 10.0;  ///< Beyond it a command is corrupt, not merely saturated.
  double max_age_periods = 2.0;       ///< Oldest acceptable answered stamp [periods].
  std::string controller_source = "impedance_controller";
  int missed_limit = 4;  ///< Consecutive misses (or refusals) → safe stop.
  /// Wall clock: periods without a new encoder sample → safe stop (the device stream is lost).
  /// Above missed_limit: a plant or card late by a few periods on a loaded machine is not lost.
  int device_lost_periods = 8;
  Vec2 damping_Nms_rad = SafeHoldConfig{}.damping_Nms_rad;  ///< Safe reaction: τ = g(q) − D q̇.
  /// Torque-rate limit |dτ/dt| per joint [N·m/s]: the applied torque moves at most this × h per
  /// period, whatever is commanded. The paper's laws need up to 8,400 / 770 N·m/s (PD, Tanh-D)
  /// and 24,900 N·m/s on joint 1 at Hogan's impact (rig profile, torque_rate_limit_test): the
  /// default keeps a margin of 2.4× / 2.6× (150 / 5 N·m per period at h = 2.5 ms).
  Vec2 max_torque_rate_Nm_s{60000.0, 2000.0};
};

SafetyConfig LoadSafetyConfig(const ConfigNode& section);

/// A JointCommand as the monitor sees it (no DDS types here).
struct CommandView {
  std::uint64_t answered_seq = 0;
  std::uint64_t answered_stamp_ns = 0;
  Vec2 tau_Nm = Vec2::Zero();
  const std::string* source = nullptr;
};

/// Per-cycle decisions of the safety layer; allocation-free after construction.
class SafetyMonitor {
 public:
  SafetyMonitor(const SafetyConfig& config, const TwoLinkParameters& nominal,
                const Vec2& tau_limit_Nm, double h_s);

  /// Checks a command answering JointState `seq` stamped `stamp_ns`, received at `now_ns`
  /// (CLOCK_MONOTONIC; 0 in lockstep, where stamps are simulated time and age is not checked).
  SafetyEvent Check(const CommandView& c, std::uint64_t seq, std::uint64_t stamp_ns,
                    std::uint64_t now_ns) const;
  /// Records this cycle's outcome (kNone: a valid command was used). Returns true if the arm
  /// must now be (or stay) in the safe reaction.
  bool Record(SafetyEvent e, std::uint64_t seq);
  /// Enters the safe reaction at once for `reason` (a signal that needs no confirmation, such
  /// as the controller's liveliness lost); no effect if already in it.
  void Trip(SafetyEvent reason);
  /// The safe reaction's torque: gravity compensation with damping.
  Vec2 SafeTorque(const Vec2& q_rad, const Vec2& qd_rad_s) const;
  /// Leaves the safe reaction (an explicit arming command).
  void Rearm();

  bool safe_stopped() const { return safe_stopped_; }
  SafetyEvent reason() const { return reason_; }
  const SafetyConfig& config() const { return config_; }
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t missed() const { return missed_; }

 private:
  SafetyConfig config_;
  TwoLinkParameters nominal_;
  Vec2 tau_limit_Nm_;
  std::uint64_t max_age_ns_;
  bool safe_stopped_ = false;
  SafetyEvent reason_ = SafetyEvent::kNone;
  int consecutive_ = 0;
  std::uint64_t last_used_seq_ = 0;
  bool used_any_ = false;
  std::uint64_t rejected_ = 0, missed_ = 0;
};

}  // namespace imp
