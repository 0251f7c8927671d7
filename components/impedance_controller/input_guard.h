#pragma once
// The controller's checks on what it reads (DESIGN §7): every incoming sample is validated
// before use, and the conditions under which impedance control must not go on — stale inputs,
// an F/T reading beyond the sensor's range, a contact force or impedance error beyond a bound,
// a near-singular Jacobian — move it to the safe reaction until re-armed.

#include <array>
#include <cstdint>

#include "imp/config_node.h"
#include "imp/types.h"

namespace imp {

enum class InputEvent {
  kNone,
  kInvalidJointState,  ///< Non-finite q or q̇, or sequence going backwards.
  kInvalidWrench,      ///< Non-finite force.
  kInvalidSetpoint,    ///< Non-finite x_d, ẋ_d, ẍ_d.
  kStaleInput,         ///< Wrench or setpoint older than the allowed age.
  kForceOutOfRange,    ///< The sensor reported a reading beyond Table 2.
  kContactForce,       ///< ‖f_e‖ beyond max_contact_force_N.
  kImpedanceError,     ///< ‖ξ‖ beyond max_impedance_error_m.
  kNearSingular,       ///< σ_min(J) below the singularity threshold.
  kJointStateMissing,  ///< Wall: no JointState for max_age + event_limit periods (joint_io silent).
};
const char* InputEventName(InputEvent e);

struct InputGuardConfig {
  double max_contact_force_N = 80.0;
  double max_impedance_error_m = 0.5;
  /// Wall clock only: oldest usable Wrench or setpoint [periods] (with event_limit, also the
  /// longest silence of the JointState stream once answering); over 2 h is a counted miss anyway.
  double max_age_periods = 8.0;
  int event_limit = 3;  ///< Consecutive events before the safe reaction.
  bool stop_near_singular = true;
};

InputGuardConfig LoadInputGuardConfig(const ConfigNode& section);

/// What one cycle saw, for the checks.
struct CycleInputs {
  std::uint64_t joint_seq = 0;
  Vec2 q_rad, qd_rad_s;
  Vec2 f_sensor_N;
  bool force_in_range = true;
  Vec2 x_d_m, xd_d_m_s, xdd_d_m_s2;
  double wrench_age_periods = 0, setpoint_age_periods = 0;  ///< 0 in lockstep.
};

/// Counts and latches input problems; allocation-free.
class InputGuard {
 public:
  explicit InputGuard(const InputGuardConfig& config) : config_(config) {}

  /// Before the control law: refuse samples that must not be used.
  InputEvent CheckInputs(const CycleInputs& in);
  /// After the law: conditions under which its torque must not be applied.
  InputEvent CheckOutcome(const Vec2& f_e_N, const Vec2& xi_m, bool near_singular) const;
  /// Records the cycle's worst event; true while the safe reaction must be (or stay) engaged.
  bool Record(InputEvent e);
  /// Enters the safe reaction at once for `reason` (needs no confirmation); no effect if in it.
  void Trip(InputEvent reason);
  void Rearm();

  bool safe_stopped() const { return safe_stopped_; }
  InputEvent reason() const { return reason_; }
  std::uint64_t rejected() const { return rejected_; }

 private:
  InputGuardConfig config_;
  bool have_seq_ = false;
  std::uint64_t last_seq_ = 0;
  int consecutive_ = 0;
  bool safe_stopped_ = false;
  InputEvent reason_ = InputEvent::kNone;
  std::uint64_t rejected_ = 0;
};

}  // namespace imp
