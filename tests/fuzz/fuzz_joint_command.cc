// libFuzzer harness: joint_io's last line of defence on JointCommand (SafetyMonitor + JointIo's
// saturation), driven cycle by cycle as joint_io's main loop drives it (wall clock): each cycle
// publishes JointState `seq`, receives a command of arbitrary content (any torques incl.
// NaN/Inf/huge, any answered_seq and stamp, any source) or none, and applies a torque.
// Input: a sequence of Cycle records (make_seeds.py writes valid, NaN, huge, stale, repeated,
// rogue-source and missing commands).
//
// Invariants: the applied torque is always finite and within Table 1; a command the monitor
// refuses never reaches the amplifiers (the previous torque is held, or the safe hold
// applies); an accepted command answers this cycle, from the controller, is finite and within
// out_of_range_factor × the limit; after a safe stop only an explicit re-arm resumes commands.

#include <cmath>
#include <cstdint>
#include <string>

#include "experiment/system_config.h"
#include "fuzz_support.h"
#include "joint_io/joint_io.h"
#include "joint_io/safety_monitor.h"

namespace {

using namespace imp;

#pragma pack(push, 1)
struct Cycle {
  double q_rad[2], qd_rad_s[2];      ///< joint_io's own JointState (made plausible below)
  double tau_Nm[2];                  ///< the command's torque, as received
  std::int64_t answered_seq_offset;  ///< answered_seq = seq + offset
  std::int64_t stamp_offset_ns;      ///< answered_stamp_ns = stamp + offset
  std::uint32_t receive_delay_ns;    ///< now = stamp + delay
  std::uint8_t got;                  ///< 0: no command this cycle (missed)
  std::uint8_t source;               ///< 0: the controller; else a rogue name
  std::uint8_t rearm;                ///< 1: an arming command arrives this cycle
  std::uint8_t seq_step;             ///< JointStates lost before the next one
};
#pragma pack(pop)

const SystemConfig& Shipped() {
  static const SystemConfig c = LoadSystemConfig(IMP_DEFAULT_CONFIG);
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const SystemConfig& c = Shipped();
  const Vec2 limit = c.joint_io.tau_limit_Nm;
  SafetyMonitor safety(c.joint_io.safety, c.nominal, limit, c.h_s);
  JointIo joint_io(c.joint_io);
  const std::uint64_t period_ns = static_cast<std::uint64_t>(c.h_s * 1e9);
  const std::string controller = c.joint_io.safety.controller_source;
  const std::string sources[] = {controller, "rogue", "", controller + "x"};
  Vec2 tau_applied = Vec2::Zero();
  bool written = false;  // the first torque sets the rate limit's base (joint_io.h)
  const Vec2 max_step = c.joint_io.safety.max_torque_rate_Nm_s * c.h_s;
  std::uint64_t seq = 1000, stamp = 1'000'000'000ULL;
  std::uint64_t last_used_seq = 0;
  bool used_any = false;
  const std::uint8_t* p = data;
  Cycle r;
  while (fuzz::NextRecord(&p, data + size, &r)) {
    const Vec2 q(fuzz::Plausible(r.q_rad[0], 4), fuzz::Plausible(r.q_rad[1], 4));
    const Vec2 qd(fuzz::Plausible(r.qd_rad_s[0], 20), fuzz::Plausible(r.qd_rad_s[1], 20));
    CommandView cmd;
    cmd.source = &sources[r.source % 4];
    cmd.answered_seq = seq + static_cast<std::uint64_t>(r.answered_seq_offset);
    cmd.answered_stamp_ns = stamp + static_cast<std::uint64_t>(r.stamp_offset_ns);
    cmd.tau_Nm = Vec2(r.tau_Nm[0], r.tau_Nm[1]);
    const std::uint64_t now = stamp + r.receive_delay_ns;
    const bool rearm = r.rearm == 1;

    const SafetyEvent e = r.got != 0 ? safety.Check(cmd, seq, stamp, now) : SafetyEvent::kMissed;
    if (e == SafetyEvent::kNone) {
      fuzz::Check(*cmd.source == controller, "accepted a command from another source");
      fuzz::Check(cmd.tau_Nm.allFinite(), "accepted a non-finite torque");
      fuzz::Check(
          (cmd.tau_Nm.cwiseAbs().array() <= c.joint_io.safety.out_of_range_factor * limit.array())
              .all(),
          "accepted a corrupt magnitude");
      fuzz::Check(cmd.answered_seq == seq && cmd.answered_stamp_ns == stamp,
                  "accepted a command that does not answer this cycle");
      fuzz::Check(now - stamp <=
                      static_cast<std::uint64_t>(c.joint_io.safety.max_age_periods * c.h_s * 1e9),
                  "accepted a stale command");
      fuzz::Check(!used_any || cmd.answered_seq >= last_used_seq, "accepted a sequence backwards");
    }
    const bool was_safe = safety.safe_stopped();
    if (rearm && was_safe) safety.Rearm();
    const Vec2 before = tau_applied;
    const bool safe = safety.Record(e, seq);
    if (was_safe && !rearm) fuzz::Check(safe, "resumed after a safe stop without re-arm");
    const bool had_written = written;
    if (safe) {
      const Vec2 hold = safety.SafeTorque(q, qd);
      tau_applied = joint_io.Write(hold);
      written = written || hold.allFinite();
    } else if (e == SafetyEvent::kNone) {
      tau_applied = joint_io.Write(cmd.tau_Nm);
      written = true;
      const Vec2 saturated = cmd.tau_Nm.cwiseMax(-limit).cwiseMin(limit);
      const Vec2 expected =
          had_written ? Vec2(saturated.cwiseMax(before - max_step).cwiseMin(before + max_step))
                      : saturated;
      fuzz::Check(tau_applied == expected,
                  "an accepted command was not applied saturated and rate limited");
      last_used_seq = seq;
      used_any = true;
    } else {
      fuzz::Check(tau_applied == before, "a refused command changed the torque");
    }
    fuzz::Check(tau_applied.allFinite(), "applied torque not finite");
    // (before ± step) − before may round one ulp beyond step: allow a relative 1e-9.
    fuzz::Check(
        !had_written ||
            ((tau_applied - before).cwiseAbs().array() <= max_step.array() * (1 + 1e-9)).all(),
        "applied torque changed faster than the rate limit");
    fuzz::Check((tau_applied.cwiseAbs().array() <= limit.array()).all(),
                "applied torque beyond Table 1");
    seq += 1 + r.seq_step % 2;
    stamp += period_ns * (1 + r.seq_step % 2);
  }
  return 0;
}
