// imp_joint_io: owns the control clock. Each period it samples the encoders, publishes
// JointState, waits (within the period) for the JointCommand answering it, saturates it to
// Table 1, limits its rate (joint_io.safety.max_torque_rate_Nm_s) and applies it to the
// amplifiers.
//
// Subscribes  imp/joint_command (JointCommand, periodic QoS).
// Publishes   imp/joint_state (JointState, periodic QoS), imp/diagnostics (with loop latency
//             JointState → JointCommand measured on this process's own clock).
// Device      the simulated plant (sim/plant_joints, sim/actuator_command) — see joint_device.h;
//             a non-finite or absurd encoder sample is refused (counted, last torque held).
// Lockstep: one cycle per plant sample. Wall: clock_nanosleep ticks at timing.h_s.

#include <cstdio>
#include <string>

#include "imp/contract/topics.h"
#include "joint_io/joint_io.h"
#include "joint_io/plant_device.h"
#include "joint_io/process_config.h"
#include "joint_io/safety_monitor.h"
#include "runtime/component.h"
#include "runtime/mailbox.h"
#include "runtime/periodic_clock.h"
#include "wire/convert.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;
namespace tp = imp::transport;

constexpr const char* kUsage =
    "imp_joint_io: encoder sampling, velocity by differentiation, torque saturation (Table 1).";

int Run(runtime::ProcessContext& ctx, const JointIoProcessConfig& config) {
  const contract::QosProfile& qos = ctx.qos;
  const bool lockstep = ctx.options.clock == contract::ClockMode::kLockstep;
  PlantJointDevice device(*ctx.participant, qos, ctx.name);
  runtime::Notifier notifier;
  runtime::Mailbox<msg::JointCommand> command(&notifier);
  auto command_reader = ctx.participant->CreateReader<msg::JointCommand>(
      contract::kJointCommand, qos.periodic, [&](const msg::JointCommand& m) { command.Put(m); });
  auto state_writer =
      ctx.participant->CreateWriter<msg::JointState>(contract::kJointState, qos.periodic);
  runtime::Component component(
      ctx,
      {{"plant I/O (sim/plant_joints, sim/actuator_command)", [&] { return device.Matched(); }},
       {"JointState readers (controller, trajectory_generator)",
        [&] { return state_writer.MatchedReaders() >= 2; }},
       {"JointCommand writer (controller)", [&] { return command_reader.MatchedWriters() >= 1; }}});
  component.SetStatusPoll([&](runtime::ComponentCounters* c) {
    c->deadline_missed = command_reader.RequestedDeadlineMissed() +
                         state_writer.OfferedDeadlineMissed() + device.DeadlineMissed();
    c->liveliness_lost = command_reader.LivelinessLost();
  });
  if (!component.AwaitPeers(30s)) return ctx.stop->requested() ? 0 : 1;
  if (!lockstep && !component.AwaitRun()) return 0;

  JointIo joint_io(config.joint_io);
  SafetyMonitor safety(config.joint_io.safety, config.nominal, config.joint_io.tau_limit_Nm,
                       ctx.timing.h_s);
  const double h = ctx.timing.h_s;
  const auto period_ns = static_cast<std::uint64_t>(h * 1e9);
  runtime::PeriodicClock clock(period_ns);
  std::uint64_t seen = 0;  // device samples consumed (lockstep)
  std::uint64_t n = 0;     // own cycle counter (wall)
  Vec2 tau_applied = Vec2::Zero();
  std::uint64_t commands_seen = 0;
  std::uint64_t commands_arrived = 0;  // JointCommands received (wall: each one is checked)
  std::optional<std::uint64_t> applied_sample;  // device sample last given a torque
  // The controller's liveliness (JointCommand writers): a loss with no JointCommand writer left
  // alive is a definitive sign that the controller is gone (lockstep: the only one, as its
  // deadlines are generous; wall: a backstop behind the 4-miss rule). A rogue writer that falls
  // silent while the controller lives is not (seen: imp_rogue's last command). Losses before
  // this process's contract started are not faults.
  std::uint64_t liveliness_lost_seen = command_reader.LivelinessLost();
  const auto controller_gone = [&](const tp::ReaderStatus& st) {
    return st.liveliness_lost > liveliness_lost_seen && st.alive_writers == 0;
  };
  while (!ctx.stop->requested()) {
    // Read: one device sample per cycle.
    std::optional<DeviceSample> sample;
    if (lockstep) {
      sample = device.WaitNext(seen, 100ms);
      component.MaybePublish();
      if (!sample) continue;
      seen = device.received();
    } else {
      if (!clock.WaitNext() && ++component.counters().overruns <= 20) {
        runtime::Log(ctx.name, "cycle " + std::to_string(n) + ": period overrun (tick skipped)");
      }
      component.MaybePublish();
      sample = device.Latest();
      if (!sample) continue;
    }
    component.StartCounting();
    if (!sample->valid) {  // a corrupt encoder sample: never used, the last torque is held
      if (++component.counters().samples_rejected <= 20)
        runtime::Log(ctx.name, "device sample " + std::to_string(sample->seq) + ": invalid");
      device.Apply(sample->seq, tau_applied);
      continue;
    }
    const std::uint64_t seq = lockstep ? sample->seq : n++;
    const double t = lockstep ? sample->t_s : static_cast<double>(seq) * h;
    const JointSample js = joint_io.Read(t, sample->reading);
    msg::JointState msg = wire::ToMessage(js, tau_applied);
    const std::uint64_t stamp = lockstep ? wire::SimStampNs(seq, h) : runtime::MonotonicNs();
    msg.header = wire::MakeHeader(seq, stamp, ctx.name);
    msg.mode = static_cast<std::uint32_t>(safety.safe_stopped() ? contract::Mode::kSafeStop
                                                                : contract::Mode::kRunning);
    state_writer.Write(msg);

    // Update: the command answering this sample (lockstep: however long it takes; wall: until
    // 80% of the period, else the last torque is held and the miss counted). In wall mode every
    // command that arrives meanwhile is checked: one that does not answer this sample (a stale
    // or repeated sequence number, a rogue writer) is refused and counted, and waiting goes on.
    msg::JointCommand cmd;
    bool got = false;
    if (lockstep) {
      const auto answered = [&] {
        const auto& c = command.LatestLocked();
        if (!c || c->answered_seq != seq) return ctx.stop->requested();
        cmd = *c;
        return true;
      };
      // Lockstep waits however long the controller takes, unless it is gone (liveliness lost)
      // or the arm is already held for that reason.
      while (!got && !ctx.stop->requested()) {
        if (controller_gone(command_reader.Status()) ||
            safety.reason() == SafetyEvent::kLivelinessLost)
          break;
        got = notifier.WaitFor(answered, 100ms) && !ctx.stop->requested();
        component.MaybePublish();
      }
    } else {
      const std::uint64_t budget = stamp + period_ns * 8 / 10;
      while (!got && !ctx.stop->requested()) {
        const std::uint64_t now = runtime::MonotonicNs();
        if (now >= budget) break;
        const bool arrived = notifier.WaitFor(
            [&] {
              if (ctx.stop->requested() || command.CountLocked() <= commands_arrived) return false;
              commands_arrived = command.CountLocked();
              cmd = *command.LatestLocked();
              return true;
            },
            std::chrono::nanoseconds(budget - now));
        if (!arrived) break;
        const std::string source = cmd.header.source;
        const SafetyEvent e = safety.Check(
            {cmd.answered_seq, cmd.answered_stamp_ns, wire::ToVec2(cmd.tau_Nm), &source}, seq,
            stamp, runtime::MonotonicNs());
        if (e == SafetyEvent::kStale || e == SafetyEvent::kWrongSource ||
            e == SafetyEvent::kSequenceBackwards) {
          ++component.counters().samples_rejected;  // refused; a valid answer may still come
          continue;
        }
        got = true;  // a valid answer, or one to refuse below (non-finite, out of range)
      }
    }
    if (ctx.stop->requested()) break;

    // The simulated plant takes one torque per sample: a wall cycle that sees the same sample
    // again (the plant was late) writes no new torque and repeats the last one (in case that
    // was lost), so that the plant gets every torque the saturation and rate limit shaped.
    const bool fresh_sample = !applied_sample || *applied_sample != sample->seq;

    // Write: a checked, saturated command; or the safe reaction. One missed or refused command
    // holds the last torque; `safety.missed_limit` in a row engage gravity compensation with
    // damping until an explicit re-arm.
    const std::uint64_t now = runtime::MonotonicNs();
    SafetyEvent event = SafetyEvent::kMissed;
    if (got) {
      const std::string source = cmd.header.source;
      event =
          safety.Check({cmd.answered_seq, cmd.answered_stamp_ns, wire::ToVec2(cmd.tau_Nm), &source},
                       seq, stamp, lockstep ? 0 : now);
      if (!lockstep)
        component.latency().Add(static_cast<double>(now - cmd.answered_stamp_ns) / 1e3);
    }
    const bool contract = got || commands_seen > 0;  // it starts with the controller's first answer
    if (got && event == SafetyEvent::kNone) ++commands_seen;
    if (event == SafetyEvent::kMissed && contract) ++component.counters().deadline_missed;
    if (event != SafetyEvent::kNone && event != SafetyEvent::kMissed)
      ++component.counters().samples_rejected;
    if (contract && event != SafetyEvent::kNone &&
        component.counters().samples_rejected + component.counters().deadline_missed <= 20) {
      runtime::Log(ctx.name, "cycle " + std::to_string(seq) + ": " + SafetyEventName(event));
    }
    const bool was_safe = safety.safe_stopped();
    if (component.TakeRearm() && was_safe) {
      safety.Rearm();
      char why[96];  // same time base as "safe stop at t=…"
      std::snprintf(why, sizeof(why), "re-armed at t=%.4f s (cycle %llu)", t,
                    static_cast<unsigned long long>(seq));
      component.SetMode(contract::Mode::kRunning, why);
      runtime::Log(ctx.name, why);
    }
    const tp::ReaderStatus commands = command_reader.Status();  // one snapshot per cycle
    if (contract && controller_gone(commands)) {
      liveliness_lost_seen = commands.liveliness_lost;
      safety.Trip(SafetyEvent::kLivelinessLost);
    } else if (commands.alive_writers > 0) {
      liveliness_lost_seen = commands.liveliness_lost;  // lost ones, others still alive
    }
    if (contract && safety.Record(event, seq)) {
      if (!was_safe) {
        char why[160];  // t: the JointState time base, which ControllerState.t_s shares
        std::snprintf(why, sizeof(why), "safe stop at t=%.4f s (cycle %llu): %s", t,
                      static_cast<unsigned long long>(seq), SafetyEventName(safety.reason()));
        component.SetMode(contract::Mode::kSafeStop, why);
        runtime::Log(ctx.name, why);
      }
      if (fresh_sample) tau_applied = joint_io.Write(safety.SafeTorque(js.q_rad, js.qd_rad_s));
    } else if (event == SafetyEvent::kNone) {
      if (fresh_sample) tau_applied = joint_io.Write(wire::ToVec2(cmd.tau_Nm));
    } else if (!contract) {
      // Before the controller's first answer (wall mode: its first cycles, or a start-up slowed
      // by a lossy link) the arm is held as in the safe reaction, never left at zero torque.
      if (fresh_sample) tau_applied = joint_io.Write(safety.SafeTorque(js.q_rad, js.qd_rad_s));
    }
    // A torque cut by the rate limit is a counted event, not a fault: the limit is itself the
    // reaction (like saturation), and a controller that keeps jumping is stopped by its own
    // impedance-error and contact-force checks (docs/safety.md).
    if (fresh_sample && joint_io.rate_limited() &&
        ++component.counters().torque_rate_limited <= 20) {
      char what[160];
      std::snprintf(what, sizeof(what), "cycle %llu: torque rate-limited to (%.2f, %.3f) N·m",
                    static_cast<unsigned long long>(seq), tau_applied(0), tau_applied(1));
      runtime::Log(ctx.name, what);
    }
    device.Apply(sample->seq, tau_applied);  // the plant steps once per sample answered
    applied_sample = sample->seq;
    ++component.counters().cycles;
  }
  component.LogSummary();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return imp::runtime::RunProcess(
      argc, argv, {"joint_io", "imp_joint_io", kUsage},
      [](const imp::SystemFile& file, const imp::runtime::ProcessOptions&) {
        return imp::LoadJointIoProcessConfig(file);
      },
      Run);
}
