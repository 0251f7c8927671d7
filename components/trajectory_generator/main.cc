// imp_trajectory_generator: the desired task motion, eq. (26) through (27–28), one step ahead.
// The trajectory is a function of time alone, so the setpoint of step k + 1 is written when
// JointState k arrives (and that of step 0 once the peers have matched): the controller holds
// the setpoint of a step before that step's JointState reaches it, and the generator is off
// the loop's critical path. Lockstep: setpoint k + 1 is for t = (k + 1) h exactly as the plant
// computes it (header.seq k + 1, simulated stamp), none after the task's last step. Wall:
// for the JointState's t_s + h.
//
// Subscribes  imp/joint_state (JointState, periodic QoS) — the step clock.
// Publishes   imp/cartesian_setpoint (CartesianSetpoint, periodic_ahead QoS), imp/diagnostics.
// One setpoint per JointState (lockstep: also any a missed JointState left unwritten), on the
// middleware thread that delivers it.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "runtime/cycle_driver.h"
#include "trajectory_generator/process_config.h"
#include "trajectory_generator/trajectory_generator.h"
#include "wire/convert.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;
namespace tp = imp::transport;

constexpr const char* kUsage =
    "imp_trajectory_generator: cubic joint segments (eq. 26) as Cartesian setpoints (27-28).";

int Run(runtime::ProcessContext& ctx, const TrajectoryProcessConfig& config) {
  runtime::Notifier notifier;
  runtime::CycleInput<msg::JointState> joint(ctx, notifier, contract::kJointState,
                                             ctx.qos.periodic);
  auto writer = ctx.participant->CreateWriter<msg::CartesianSetpoint>(contract::kCartesianSetpoint,
                                                                      ctx.qos.periodic_ahead);
  runtime::Component component(
      ctx, {{"JointState writer (joint_io)", [&] { return joint.reader().MatchedWriters() >= 1; }},
            runtime::ReadersMatched(ctx, "CartesianSetpoint reader (controller)", writer, 1)});
  component.SetStatusPoll([&](runtime::ComponentCounters* c) {
    c->deadline_missed = joint.reader().RequestedDeadlineMissed() + writer.OfferedDeadlineMissed();
  });
  runtime::CycleDriver driver(ctx, component, notifier);
  if (!component.AwaitPeers(30s)) return driver.PeerFailureStatus();

  const TrajectoryGenerator generator(config.nominal, config.trajectory);
  const bool lockstep = driver.lockstep();
  const double h = ctx.timing.h_s;
  const auto steps = static_cast<std::uint64_t>(std::llround(ctx.timing.duration_s / h));
  // The setpoint of step `seq` for time `t_s`. Lockstep: t_s = seq h, the plant's double (not
  // t_k + h), on the simulated stamp of that step.
  const auto write = [&](std::uint64_t seq, double t_s) {
    msg::CartesianSetpoint msg = wire::ToMessage(generator.Update(t_s));
    msg.header = wire::MakeHeader(seq, lockstep ? wire::SimStampNs(seq, h) : runtime::MonotonicNs(),
                                  ctx.name);
    writer.Write(msg);
  };
  // The controller needs the setpoints of the first steps before their JointStates.
  const std::uint64_t ahead = lockstep ? contract::kStepsAhead : 1;
  std::uint64_t unwritten = 0;  // lockstep: the first step whose setpoint is not yet written
  const auto write_up_to = [&](std::uint64_t last) {
    for (; unwritten <= last && unwritten < steps; ++unwritten) {
      write(unwritten, static_cast<double>(unwritten) * h);
    }
  };
  if (lockstep) {
    write_up_to(ahead - 1);
  } else {
    write(0, 0.0);
  }
  // On the middleware thread that delivers each JointState, in both modes: one thread wake-up
  // fewer. Lockstep: JointState k + 1 may come without k (joint_io's keep-last 1 writer need
  // not wait for this reader, which is off the loop), so every setpoint up to k + 1 + ahead
  // not yet written is written then; none after the task's last step.
  driver.RunOnArrival(joint, [&](const msg::JointState& js) {
    component.StartCounting();
    if (lockstep) {
      unwritten = std::max(unwritten, js.header.seq);  // none for steps already past
      write_up_to(js.header.seq + ahead);
    } else {
      write(js.header.seq + 1, js.t_s + h);
    }
    ++component.counters().cycles;
  });
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return imp::runtime::RunProcess(
      argc, argv, {"trajectory_generator", "imp_trajectory_generator", kUsage},
      [](const imp::SystemFile& file, const imp::runtime::ProcessOptions&) {
        return imp::LoadTrajectoryProcessConfig(file);
      },
      Run);
}
