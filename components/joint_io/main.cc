// imp_joint_io: owns the control clock. Each period it samples the encoders, publishes
// JointState, waits (within the period) for the JointCommand answering it, saturates it to
// Table 1 and applies it to the amplifiers.
//
// Subscribes  imp/joint_command (JointCommand, periodic QoS).
// Publishes   imp/joint_state (JointState, periodic QoS), imp/diagnostics (with loop latency
//             JointState → JointCommand measured on this process's own clock).
// Device      the simulated plant (sim/plant_joints, sim/actuator_command) — see joint_device.h.
// Lockstep: one cycle per plant sample. Wall: clock_nanosleep ticks at timing.h_s.

#include <string>

#include "joint_io/joint_io.h"
#include "joint_io/plant_device.h"
#include "runtime/component.h"
#include "runtime/mailbox.h"
#include "runtime/periodic_clock.h"
#include "wire/convert.h"
#include "wire/topics.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;
namespace tp = imp::transport;

constexpr const char* kUsage =
    "imp_joint_io: encoder sampling, velocity by differentiation, torque saturation (Table 1).";

int Run(runtime::ProcessContext& ctx) {
  const runtime::QosProfile& qos = ctx.qos;
  const bool lockstep = ctx.options.clock == runtime::ClockMode::kLockstep;
  PlantJointDevice device(*ctx.participant, qos, ctx.name);
  runtime::Notifier notifier;
  runtime::Mailbox<tp::JointCommand> command(&notifier);
  auto command_reader = ctx.participant->CreateReader<tp::JointCommand>(
      wire::kJointCommand, qos.periodic, [&](const tp::JointCommand& m) { command.Put(m); });
  auto state_writer =
      ctx.participant->CreateWriter<tp::JointState>(wire::kJointState, qos.periodic);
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

  JointIo joint_io(ctx.config.joint_io);
  const double h = ctx.config.h_s;
  const auto period_ns = static_cast<std::uint64_t>(h * 1e9);
  runtime::PeriodicClock clock(period_ns);
  std::uint64_t seen = 0;  // device samples consumed (lockstep)
  std::uint64_t n = 0;     // own cycle counter (wall)
  Vec2 tau_applied = Vec2::Zero();
  std::uint64_t commands_seen = 0;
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
    const std::uint64_t seq = lockstep ? sample->seq : n++;
    component.StartCounting();
    const double t = lockstep ? sample->t_s : static_cast<double>(seq) * h;
    const JointSample js = joint_io.Read(t, sample->reading);
    tp::JointState msg = wire::ToMessage(js, tau_applied);
    const std::uint64_t stamp = lockstep ? wire::SimStampNs(seq, h) : runtime::MonotonicNs();
    msg.header = wire::MakeHeader(seq, stamp, ctx.name);
    msg.mode = static_cast<std::uint32_t>(wire::Mode::kRunning);
    state_writer.Write(msg);

    // Update: the command answering this sample (lockstep: however long it takes; wall: until
    // 80% of the period, else the last torque is held and the miss counted).
    tp::JointCommand cmd;
    const auto answered = [&] {
      const auto& c = command.LatestLocked();
      if (!c || c->answered_seq != seq) return ctx.stop->requested();
      cmd = *c;
      return true;
    };
    bool got = false;
    if (lockstep) {
      while (!got && !ctx.stop->requested()) {
        got = notifier.WaitFor(answered, 100ms) && !ctx.stop->requested();
        component.MaybePublish();
      }
    } else {
      const std::uint64_t budget = stamp + period_ns * 8 / 10;
      const std::uint64_t now = runtime::MonotonicNs();
      got = now < budget && notifier.WaitFor(answered, std::chrono::nanoseconds(budget - now));
      got = got && !ctx.stop->requested();
    }
    if (ctx.stop->requested()) break;

    // Write: saturated torque to the amplifiers.
    if (got) {
      ++commands_seen;
      if (!lockstep) {  // the command echoes our own stamp: latency on our clock only
        component.latency().Add(
            static_cast<double>(runtime::MonotonicNs() - cmd.answered_stamp_ns) / 1e3);
      }
      tau_applied = joint_io.Write(wire::ToVec2(cmd.tau_Nm));
    } else if (commands_seen > 0) {  // the contract starts with the controller's first answer
      if (++component.counters().deadline_missed <= 20) {
        runtime::Log(ctx.name, "cycle " + std::to_string(seq) +
                                   ": no JointCommand within 80% of the period; torque held");
      }
    }
    device.Apply(sample->seq, tau_applied);  // the plant steps once per sample answered
    ++component.counters().cycles;
  }
  component.LogSummary();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return imp::runtime::RunProcess(argc, argv, "joint_io", kUsage, Run);
}
