#pragma once
// joint_io's whole cycle without DDS, in the two halves around the wait for the controller:
// Read (device sample → JointState) and Answer (the JointCommand answering it, or none →
// checked, saturated, rate-limited torque or the safe hold), with the safety monitor's
// decisions (refusals, misses, safe stop on a stream of them or on the controller's lost
// liveliness, re-arm on request). The process main only moves values between DDS, the device
// and these calls; unit tests drive it case by case (tests/joint_io_cycle_test.cc).

#include <cstdint>
#include <optional>
#include <string>

#include "joint_io/joint_device.h"
#include "joint_io/joint_io.h"
#include "joint_io/safety_monitor.h"

namespace imp {

/// Validated parameters of the cycle; plain values, loaded elsewhere.
struct JointIoCycleConfig {
  JointIoConfig joint_io;     ///< `joint_io:` (h, Table 1 limits, velocity filter, safety).
  TwoLinkParameters nominal;  ///< Model of the safe hold's gravity compensation.
};

/// What joint_io publishes for one device sample, or that the sample is refused.
struct JointIoReadout {
  /// False: a corrupt sample, or the same one again for device_lost_periods (the encoder
  /// stream is lost: nothing new to publish); apply tau_applied_Nm, no JointState.
  bool valid = false;
  JointSample joint;                   ///< JointState payload.
  Vec2 tau_applied_Nm = Vec2::Zero();  ///< Torque last applied (JointState.tau_applied_Nm).
  bool safe_stopped = false;           ///< JointState.mode: safe stop (else running).
  std::uint64_t samples_rejected = 0;  ///< 1 for a corrupt sample.
  bool report = false;                 ///< Log the refusal: one of the first 20.
  bool device_lost = false;            ///< The encoder stream is lost (kDeviceLost).
  std::uint32_t faults = 0;            ///< The device's fault bits on this sample.
  bool stopped = false;                ///< Entered the safe stop in this call; why: stop_reason.
  SafetyEvent stop_reason = SafetyEvent::kNone;  ///< kDeviceLost or kDeviceFault.
};

/// What the re-arm step decided in one cycle.
struct JointIoRearm {
  bool rearmed = false;  ///< Left the safe stop.
  /// A re-arm requested after a device fault: reset the device's faults (JointDevice::Enable)
  /// now; the re-arm follows at the first sample without a fault (device_lost_periods at most).
  bool reset_device = false;
  /// No sample without a fault came in that time: the re-arm is refused, the arm stays held.
  bool refused = false;
  std::uint32_t faults = 0;  ///< The faults still reported when refused (IMP_JOINT_FAULT_*).
};

/// The controller's JointCommand writers as the reader sees them.
struct CommandLiveliness {
  std::uint64_t liveliness_lost = 0;  ///< Cumulative liveliness losses.
  int alive_writers = 0;
};

/// Everything the answer half sees.
struct JointIoAnswerInput {
  std::uint64_t seq = 0;         ///< The JointState's sequence number.
  double t_s = 0;                ///< Its time (the time base of mode-change reasons).
  std::uint64_t stamp_ns = 0;    ///< Its stamp.
  std::uint64_t now_ns = 0;      ///< CLOCK_MONOTONIC now (wall); 0 in lockstep (no age check).
  std::uint64_t device_seq = 0;  ///< The device sample being answered.
  std::optional<CommandView> command;  ///< The JointCommand answering it; none: missed.
  /// Two different JointCommands answered it (then `command` is empty), or `late_conflicts`
  /// earlier JointStates got a second, different answer after theirs was applied: neither is
  /// used, the cycle counts as refused (AnswerBook).
  bool conflict = false;
  std::uint64_t late_conflicts = 0;
  bool rearm_requested = false;  ///< An explicit re-arm since the last cycle.
  CommandLiveliness liveliness;  ///< One snapshot per cycle.
  /// Wall: joint_io itself skipped ticks within the last lease (the host or it paused), so a
  /// liveliness loss now may be the pause's rather than the controller's; the miss rule still
  /// holds the arm if the controller does not answer.
  bool paused_within_lease = false;
};

/// What the answer half decided.
struct JointIoAnswer {
  Vec2 tau_Nm = Vec2::Zero();  ///< To apply to the device sample (the last torque if held).
  SafetyEvent event = SafetyEvent::kNone;            ///< kMissed: no command in time.
  bool report_event = false;                         ///< Log `event`: one of the first 20.
  bool rearmed = false;                              ///< A requested re-arm left the safe stop.
  bool reset_device = false, rearm_refused = false;  ///< As JointIoRearm's.
  std::uint32_t refused_faults = 0;
  bool stopped = false;  ///< Entered the safe stop; why: stop_reason.
  SafetyEvent stop_reason = SafetyEvent::kNone;
  bool rate_limited = false;         ///< The torque-rate limit cut tau_Nm.
  bool report_rate_limit = false;    ///< Log it: one of the first 20.
  std::optional<double> latency_us;  ///< Wall: JointState stamp → command use [µs].
  // Counters to add to the process's Diagnostics.
  std::uint64_t deadline_missed = 0, samples_rejected = 0, torque_rate_limited = 0;
  std::uint64_t conflicting_answers = 0;
};

/// joint_io's cycle over a constant model; allocation-free.
class JointIoCycle {
 public:
  /// `liveliness_lost_at_start`: losses before the contract started are not faults.
  JointIoCycle(const JointIoCycleConfig& config, std::uint64_t liveliness_lost_at_start);

  /// The read half for a device sample taken at `t_s`. Wall: the same device sample read for
  /// more than missed_limit cycles in a row means the stream is lost: the safe reaction at
  /// once (on the last valid sample's state) and no JointState on frozen positions. A sample
  /// with a device fault enters the safe reaction at once (kDeviceFault; it lasts until a
  /// re-arm with the fault gone); with an encoder error its positions are not used either.
  JointIoReadout Read(const DeviceSample& sample, double t_s);
  /// Wall: a JointCommand arriving while waiting. False: refused (stale, repeated, foreign) —
  /// count one rejected sample and wait on; true: it ends the wait (Answer judges it fully).
  bool Screen(const CommandView& c, std::uint64_t seq, std::uint64_t stamp_ns,
              std::uint64_t now_ns);
  /// False for a command Answer would refuse whatever it answers (non-finite, out of range).
  bool Usable(const CommandView& c) const {
    return safety_.Check(c, c.answered_seq, c.answered_stamp_ns, 0) == SafetyEvent::kNone;
  }
  /// Lockstep: the device has sent no new sample within its bound of wall time after the last
  /// torque (the plant or its link dead; main.cc keeps the time): the safe reaction at once
  /// (kDeviceLost) on the last valid state. True if this call entered it; false if the arm was
  /// held already or the contract has not started (no valid command yet).
  bool DeviceSilent();
  /// Lockstep: waiting for an answer ends once the controller is gone (its liveliness lost
  /// with no JointCommand writer alive) or the arm is already held for that reason.
  bool StopWaiting(const CommandLiveliness& l) const;
  /// The answer half: the command answering `in.seq` (or none) → the torque to apply. A re-arm
  /// after a device fault is two-step (reset_device, then rearmed or rearm_refused): what a
  /// drive wants, no torque from the controller while the device still reports the fault.
  JointIoAnswer Answer(const JointIoAnswerInput& in);

  /// The re-arm step (Answer's first): `requested` an explicit re-arm since the last cycle. The
  /// process calls it alone for a cycle whose sample cannot be answered while device_faulted()
  /// (an encoder error: no JointState), so that such a fault can be reset too.
  JointIoRearm StepRearm(bool requested);

  bool safe_stopped() const { return safety_.safe_stopped(); }
  /// Held for a fault the device reported (kDeviceFault).
  bool device_faulted() const {
    return safety_.safe_stopped() && safety_.reason() == SafetyEvent::kDeviceFault;
  }

 private:
  bool ControllerGone(const CommandLiveliness& l) const;

  JointIo joint_io_;
  SafetyMonitor safety_;
  JointSample joint_;  ///< The sample being answered.
  Vec2 tau_applied_Nm_ = Vec2::Zero();
  std::optional<std::uint64_t> applied_sample_;  ///< Device sample last given a torque.
  std::optional<std::uint64_t> read_sample_;     ///< Device sample last read.
  std::uint32_t read_faults_ = 0;                ///< Its fault bits.
  int rearm_wait_ = 0;  ///< Cycles left for a sample without a fault after a device reset.
  int repeats_ = 0;     ///< Cycles it has been read again in a row.
  std::uint64_t commands_used_ = 0;  ///< Valid commands so far (the contract).
  std::uint64_t liveliness_lost_seen_;
  std::uint64_t rejected_ = 0, missed_ = 0, rate_limited_ = 0;  ///< Totals, for the logs.
};

/// Mode-change reasons as Diagnostics carry them ("re-armed at t=…", "safe stop at t=…").
std::string JointIoRearmReason(double t_s, std::uint64_t seq);
std::string JointIoSafeStopReason(double t_s, std::uint64_t seq, SafetyEvent reason);
/// "re-arm refused at t=… (cycle …): the device still reports: amplifier fault".
std::string JointIoRearmRefusedReason(double t_s, std::uint64_t seq, std::uint32_t faults);
/// The log line of a torque cut by the rate limit.
std::string JointIoRateLimitReport(std::uint64_t seq, const Vec2& tau_Nm);

}  // namespace imp
