#pragma once
// The impedance controller's whole cycle without DDS: input checks → law → outcome checks →
// re-arm → safe stop → hold (DESIGN §7). The process main only converts messages to a
// ControllerCycleInput and the ControllerCycleOutput back to JointCommand, ControllerState and
// mode changes; unit tests drive it case by case (tests/controller_cycle_test.cc).

#include <cstdint>
#include <optional>
#include <string>

#include "imp/arm_model.h"
#include "imp/safe_hold.h"
#include "impedance_controller/impedance_controller.h"
#include "impedance_controller/input_guard.h"

namespace imp {

/// Validated parameters of the cycle; plain values, loaded elsewhere.
struct ControllerCycleConfig {
  TwoLinkParameters nominal;    ///< Model of the law and of the safe hold.
  ControllerConfig controller;  ///< Law, gains, filter, input guard (`controller:`).
  SafeHoldConfig hold;          ///< Safe hold τ = g(q) − D q̇, saturated to Table 1.
};

/// One JointState with the newest Wrench and CartesianSetpoint.
struct ControllerCycleInput {
  std::uint64_t joint_seq = 0;
  JointSample joint;
  Vec2 f_sensor_N = Vec2::Zero();  ///< Planar force in the sensor frame [N].
  bool force_in_range = true;      ///< The sensor's own range check (Table 2).
  TaskReference setpoint;
  /// Wall clock: time since the Wrench / CartesianSetpoint arrived [periods h]; 0 in lockstep.
  double wrench_age_periods = 0, setpoint_age_periods = 0;
  bool rearm_requested = false;  ///< An explicit re-arm (ModeCommand run) since the last cycle.
};

/// What one cycle decided. No command (tau_Nm empty): the sample was refused and joint_io holds.
struct ControllerCycleOutput {
  std::optional<Vec2> tau_Nm;            ///< JointCommand torque: τ of (14), or the safe hold.
  ControllerOutput state;                ///< ControllerState contents (state.tau_Nm: the law's τ).
  bool safe_stopped = false;             ///< ControllerState.mode: safe stop (else running).
  InputEvent event = InputEvent::kNone;  ///< This cycle's event (refusal or outcome).
  bool report_event = false;             ///< Log `event`: one of the first 20 rejections.
  // Mode changes, in this order within the cycle.
  bool started = false;  ///< First answer: the controller is now running.
  bool rearmed = false;  ///< A requested re-arm left the safe stop.
  bool stopped = false;  ///< Entered the safe stop; why: stop_reason.
  InputEvent stop_reason = InputEvent::kNone;
  // Counters to add to the process's Diagnostics.
  std::uint64_t samples_rejected = 0;  ///< 1 if the sample was refused.
  std::uint64_t deadline_missed = 0;   ///< 1 if the Wrench was older than 2 periods (wall).
};

/// The controller's cycle over a constant model; allocation-free.
class ControllerCycle {
 public:
  /// Throws imp::Error if the gains break Theorem 3.1 (as ImpedanceController).
  explicit ControllerCycle(const ControllerCycleConfig& config);

  ControllerCycleOutput Update(const ControllerCycleInput& in);
  /// Wall, between cycles: `age_periods` since the last JointState arrived. Once answering, a
  /// silence beyond max_age_periods + event_limit (the bound of the stale-input rule: 11 periods)
  /// means joint_io (or its encoder stream) is gone:
  /// the safe reaction is latched (later JointStates get the hold until a re-arm). True: it
  /// was entered now (reason kJointStateMissing).
  bool CheckJointStateSilence(double age_periods);

  bool safe_stopped() const { return guard_.safe_stopped(); }
  const ControllerCycleConfig& config() const { return config_; }

 private:
  ControllerCycleConfig config_;
  ImpedanceController controller_;
  InputGuard guard_;
  bool answered_ = false;       ///< Any command sent yet.
  bool rearm_pending_ = false;  ///< A request seen on a refused sample waits for an answer.
};

/// Mode-change reasons as Diagnostics carry them ("re-armed at t=…", "safe stop at t=… s: …").
std::string ControllerRearmReason(double t_s);
std::string ControllerSafeStopReason(double t_s, InputEvent reason);

}  // namespace imp
