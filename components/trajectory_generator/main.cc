// imp_trajectory_generator: the desired task motion, eq. (26) through (27–28), for each
// JointState's time. In wall mode it looks one period ahead, so that the setpoint the
// controller holds when the next JointState arrives is the one for that instant.
//
// Subscribes  imp/joint_state (JointState, periodic QoS) — its t_s is the time base.
// Publishes   imp/cartesian_setpoint (CartesianSetpoint, periodic QoS), imp/diagnostics.
// Lockstep: one setpoint per JointState, on this thread. Wall: one per JointState, on the
// middleware thread that delivers it.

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
                                                                      ctx.qos.periodic);
  runtime::Component component(
      ctx,
      {{"JointState writer (joint_io)", [&] { return joint.reader().MatchedWriters() >= 1; }},
       {"CartesianSetpoint reader (controller)", [&] { return writer.MatchedReaders() >= 1; }}});
  component.SetStatusPoll([&](runtime::ComponentCounters* c) {
    c->deadline_missed = joint.reader().RequestedDeadlineMissed() + writer.OfferedDeadlineMissed();
  });
  runtime::CycleDriver driver(ctx, component, notifier);
  if (!component.AwaitPeers(30s)) return driver.PeerFailureStatus();

  const TrajectoryGenerator generator(config.nominal, config.trajectory);
  const bool lockstep = driver.lockstep();
  const double lead_s = lockstep ? 0.0 : ctx.timing.h_s;
  if (!lockstep) {  // the controller needs a setpoint already for the first JointState
    msg::CartesianSetpoint first = wire::ToMessage(generator.Update(0.0));
    first.header = wire::MakeHeader(0, runtime::MonotonicNs(), ctx.name);
    writer.Write(first);
  }
  driver.RunOnInputs(
      [&](const msg::JointState& js) {
        msg::CartesianSetpoint msg = wire::ToMessage(generator.Update(js.t_s + lead_s));
        msg.header =
            wire::MakeHeader(js.header.seq + (lockstep ? 0 : 1),
                             lockstep ? js.header.stamp_ns : runtime::MonotonicNs(), ctx.name);
        writer.Write(msg);
        ++component.counters().cycles;
      },
      joint);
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
