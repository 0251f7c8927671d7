#include "joint_io/joint_io_cycle.h"

#include <cstdio>

namespace imp {
namespace {

constexpr std::uint64_t kReported = 20;  // logs stay short under a stream of faults

}  // namespace

JointIoCycle::JointIoCycle(const JointIoCycleConfig& config, std::uint64_t liveliness_lost_at_start)
    : joint_io_(config.joint_io),
      safety_(config.joint_io.safety, config.nominal, config.joint_io.tau_limit_Nm,
              config.joint_io.h_s),
      liveliness_lost_seen_(liveliness_lost_at_start) {}

JointIoReadout JointIoCycle::Read(const DeviceSample& sample, double t_s) {
  JointIoReadout r;
  repeats_ = read_sample_ && *read_sample_ == sample.seq ? repeats_ + 1 : 0;
  read_sample_ = sample.seq;
  if (repeats_ >= safety_.config().device_lost_periods && commands_used_ > 0) {
    // The device has sent nothing new for device_lost_periods (dead or stale stream): the arm
    // is held on the last valid state, and no JointState repeats frozen positions.
    r.device_lost = true;
    if (!safety_.safe_stopped()) {
      safety_.Trip(SafetyEvent::kDeviceLost);
      r.stopped = true;
      r.stop_reason = SafetyEvent::kDeviceLost;
      tau_applied_Nm_ = joint_io_.Write(safety_.SafeTorque(joint_.q_rad, joint_.qd_rad_s));
    }
    r.tau_applied_Nm = tau_applied_Nm_;
    r.safe_stopped = true;
    return r;
  }
  r.faults = read_faults_ = sample.faults;
  if (sample.faults != 0 && !safety_.safe_stopped()) {
    // The device's own alarm needs no confirmation: held at once, on the last state the
    // encoders gave that can be trusted.
    safety_.Trip(SafetyEvent::kDeviceFault);
    r.stopped = true;
    r.stop_reason = SafetyEvent::kDeviceFault;
    tau_applied_Nm_ = joint_io_.Write(safety_.SafeTorque(joint_.q_rad, joint_.qd_rad_s));
  }
  r.tau_applied_Nm = tau_applied_Nm_;
  r.safe_stopped = safety_.safe_stopped();
  if (!sample.valid || (sample.faults & IMP_JOINT_FAULT_ENCODER) !=
                           0) {  // a corrupt encoder sample: never used, the last torque is held
    r.samples_rejected = 1;
    r.report = ++rejected_ <= kReported;
    return r;
  }
  r.valid = true;
  r.joint = joint_ = joint_io_.Read(t_s, sample.reading);
  return r;
}

bool JointIoCycle::DeviceSilent() {
  if (commands_used_ == 0 || safety_.safe_stopped()) return false;
  safety_.Trip(SafetyEvent::kDeviceLost);
  tau_applied_Nm_ = joint_io_.Write(safety_.SafeTorque(joint_.q_rad, joint_.qd_rad_s));
  return true;
}

bool JointIoCycle::Screen(const CommandView& c, std::uint64_t seq, std::uint64_t stamp_ns,
                          std::uint64_t now_ns) {
  const SafetyEvent e = safety_.Check(c, seq, stamp_ns, now_ns);
  if (e == SafetyEvent::kStale || e == SafetyEvent::kWrongSource ||
      e == SafetyEvent::kSequenceBackwards) {
    ++rejected_;  // refused; a valid answer may still come
    return false;
  }
  return true;  // a valid answer, or one that Answer refuses (non-finite, out of range)
}

// A liveliness loss with no JointCommand writer left alive is a definitive sign that the
// controller is gone (lockstep: the only one, as its deadlines are generous; wall: a backstop
// behind the miss rule). A rogue writer that falls silent while the controller lives is not
// (seen: imp_rogue's last command).
bool JointIoCycle::ControllerGone(const CommandLiveliness& l) const {
  return l.liveliness_lost > liveliness_lost_seen_ && l.alive_writers == 0;
}

bool JointIoCycle::StopWaiting(const CommandLiveliness& l) const {
  return ControllerGone(l) || safety_.reason() == SafetyEvent::kLivelinessLost;
}

JointIoAnswer JointIoCycle::Answer(const JointIoAnswerInput& in) {
  JointIoAnswer a;
  // The simulated plant takes one torque per sample: a wall cycle that sees the same sample
  // again (the plant was late) writes no new torque and repeats the last one (in case that
  // was lost), so that the plant gets every torque the saturation and rate limit shaped.
  const bool fresh_sample = !applied_sample_ || *applied_sample_ != in.device_seq;
  applied_sample_ = in.device_seq;

  a.event = SafetyEvent::kMissed;
  if (in.command) {
    a.event = safety_.Check(*in.command, in.seq, in.stamp_ns, in.now_ns);
    if (in.now_ns != 0) {
      a.latency_us = static_cast<double>(in.now_ns - in.command->answered_stamp_ns) / 1e3;
    }
  }
  // Two answers to one JointState: whichever is the controller's, the other writer can command
  // the arm, so neither is applied (nor the one of this cycle after a late second answer).
  const bool conflict = in.conflict || in.late_conflicts > 0;
  if (conflict) {
    a.event = SafetyEvent::kConflictingAnswers;
    a.conflicting_answers = (in.conflict ? 1 : 0) + in.late_conflicts;
  }
  // The contract starts with the controller's first valid answer.
  const bool contract = in.command.has_value() || conflict || commands_used_ > 0;
  if (in.command && a.event == SafetyEvent::kNone) ++commands_used_;
  if (a.event == SafetyEvent::kMissed && contract) {
    a.deadline_missed = 1;
    ++missed_;
  }
  if (a.event != SafetyEvent::kNone && a.event != SafetyEvent::kMissed && !conflict) {
    a.samples_rejected = 1;
    ++rejected_;
  }
  if (conflict) ++rejected_;  // for the log's limit
  a.report_event = contract && a.event != SafetyEvent::kNone && rejected_ + missed_ <= kReported;

  const bool was_safe = safety_.safe_stopped();
  const JointIoRearm rearm = StepRearm(in.rearm_requested);
  a.rearmed = rearm.rearmed;
  a.reset_device = rearm.reset_device;
  a.rearm_refused = rearm.refused;
  a.refused_faults = rearm.faults;
  // A valid answer in this very cycle proves the controller is there: a loss reported with it
  // is old news (seen: a host pause longer than the lease, after which the middleware reports
  // the loss before the controller's next write restores its liveliness).
  const bool answered_now = in.command.has_value() && a.event == SafetyEvent::kNone;
  const bool not_evidence = answered_now || in.paused_within_lease;
  if (contract && ControllerGone(in.liveliness) && !not_evidence) {
    liveliness_lost_seen_ = in.liveliness.liveliness_lost;
    safety_.Trip(SafetyEvent::kLivelinessLost);
  } else if (in.liveliness.alive_writers > 0 || not_evidence) {
    liveliness_lost_seen_ = in.liveliness.liveliness_lost;  // accounted for: not a fault
  }

  // One missed or refused command holds the last torque; `safety.missed_limit` in a row engage
  // gravity compensation with damping until an explicit re-arm. Before the controller's first
  // answer the arm is held as in the safe reaction, never left at zero torque.
  const bool hold = contract ? safety_.Record(a.event, in.seq) : a.event != SafetyEvent::kNone;
  if (contract && hold && !was_safe) {
    a.stopped = true;
    a.stop_reason = safety_.reason();
  }
  if (fresh_sample) {
    if (hold) {
      tau_applied_Nm_ = joint_io_.Write(safety_.SafeTorque(joint_.q_rad, joint_.qd_rad_s));
    } else if (a.event == SafetyEvent::kNone) {
      tau_applied_Nm_ = joint_io_.Write(in.command->tau_Nm);
    }
    // A torque cut by the rate limit is a counted event, not a fault: the limit is itself the
    // reaction (like saturation); docs/safety.md.
    if (joint_io_.rate_limited()) {
      a.rate_limited = true;
      a.torque_rate_limited = 1;
      a.report_rate_limit = ++rate_limited_ <= kReported;
    }
  }
  a.tau_Nm = tau_applied_Nm_;
  return a;
}

JointIoRearm JointIoCycle::StepRearm(bool requested) {
  JointIoRearm r;
  if (!safety_.safe_stopped()) {
    rearm_wait_ = 0;
  } else if (requested && device_faulted()) {
    r.reset_device = true;  // a latched fault whose cause is gone is cleared by the device
    rearm_wait_ = safety_.config().device_lost_periods;
  } else if (requested) {
    safety_.Rearm();
    r.rearmed = true;
  } else if (rearm_wait_ > 0 && read_faults_ == 0) {
    rearm_wait_ = 0;  // the reset took: this sample is healthy
    safety_.Rearm();
    r.rearmed = true;
  } else if (rearm_wait_ > 0 && --rearm_wait_ == 0) {
    r.refused = true;
    r.faults = read_faults_;
  }
  return r;
}

std::string JointIoRearmReason(double t_s, std::uint64_t seq) {
  char why[96];  // same time base as "safe stop at t=…"
  std::snprintf(why, sizeof(why), "re-armed at t=%.4f s (cycle %llu)", t_s,
                static_cast<unsigned long long>(seq));
  return why;
}

std::string JointIoSafeStopReason(double t_s, std::uint64_t seq, SafetyEvent reason) {
  char why[160];  // t: the JointState time base, which ControllerState.t_s shares
  std::snprintf(why, sizeof(why), "safe stop at t=%.4f s (cycle %llu): %s", t_s,
                static_cast<unsigned long long>(seq), SafetyEventName(reason));
  return why;
}

std::string JointIoRearmRefusedReason(double t_s, std::uint64_t seq, std::uint32_t faults) {
  char why[192];  // same time base as "safe stop at t=…"
  std::snprintf(why, sizeof(why),
                "re-arm refused at t=%.4f s (cycle %llu): the device still reports: %s", t_s,
                static_cast<unsigned long long>(seq), DeviceFaultNames(faults).c_str());
  return why;
}

std::string JointIoRateLimitReport(std::uint64_t seq, const Vec2& tau_Nm) {
  char what[160];
  std::snprintf(what, sizeof(what), "cycle %llu: torque rate-limited to (%.2f, %.3f) N·m",
                static_cast<unsigned long long>(seq), tau_Nm(0), tau_Nm(1));
  return what;
}

}  // namespace imp
