// imp_impedance_controller: one cycle of the impedance controller per JointState.
//
// Subscribes  imp/joint_state (JointState), imp/wrench (Wrench) — periodic QoS — and
//             imp/cartesian_setpoint (CartesianSetpoint, periodic_ahead QoS), deadline offered
//             and requested.
// Publishes   imp/joint_command (JointCommand, periodic QoS), imp/controller_state
//             (ControllerState, state QoS), imp/diagnostics.
// Lockstep: cycle k runs once JointState, Wrench and CartesianSetpoint of step k are all in
// (the setpoint usually first: it is written a step ahead, so that of k + 1 may be in too).
// Wall: every new JointState runs a cycle, on the middleware thread that delivers it, with the
// newest Wrench and CartesianSetpoint, whose ages the cycle checks (Fast DDS rounds deadline
// timers to whole milliseconds); between cycles, every period, the JointState stream's silence
// (joint_io frozen or gone, its encoder stream lost) is checked against the same age bound.
// Diagnostics latency: the Wrench transport latency [us], arrival here minus the force_sensor's
// stamp, each sample once (one clock: one machine).

#include "impedance_controller/controller_cycle.h"
#include "impedance_controller/controller_messages.h"
#include "impedance_controller/process_config.h"
#include "runtime/cycle_driver.h"
#include "wire/convert.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;
namespace tp = imp::transport;

constexpr const char* kUsage =
    "imp_impedance_controller: inverse-dynamics impedance control (eq. 14) with the PD (23),\n"
    "Tanh-D (24) or Hogan (25) acceleration; one cycle per JointState.";

int Run(runtime::ProcessContext& ctx, const ControllerProcessConfig& config) {
  runtime::Notifier notifier;
  runtime::CycleInput<msg::JointState> joint(ctx, notifier, contract::kJointState,
                                             ctx.qos.periodic);
  runtime::CycleInput<msg::Wrench> wrench(ctx, notifier, contract::kWrench, ctx.qos.periodic);
  runtime::CycleInput<msg::CartesianSetpoint> setpoint(ctx, notifier, contract::kCartesianSetpoint,
                                                       ctx.qos.periodic_ahead);
  auto command_writer =
      ctx.participant->CreateWriter<msg::JointCommand>(contract::kJointCommand, ctx.qos.periodic);
  auto state_writer = ctx.participant->CreateWriter<msg::ControllerState>(
      contract::kControllerState, ctx.qos.state);
  std::vector<runtime::PeerRequirement> peers = {
      {"JointState writer (joint_io)", [&] { return joint.reader().MatchedWriters() >= 1; }},
      {"Wrench writer (force_sensor)", [&] { return wrench.reader().MatchedWriters() >= 1; }},
      {"CartesianSetpoint writer (trajectory_generator)",
       [&] { return setpoint.reader().MatchedWriters() >= 1; }},
      runtime::ReadersMatched(ctx, "JointCommand reader (joint_io)", command_writer, 1)};
  // Simulated runs are always observed: nothing may be written to no one.
  const bool lockstep = ctx.options.clock == contract::ClockMode::kLockstep;
  peers.push_back(runtime::ReadersMatched(ctx, "ControllerState reader (scorer)", state_writer,
                                          lockstep ? 1 : 0));
  runtime::Component component(ctx, peers);
  component.SetStatusPoll([&](runtime::ComponentCounters* c) {
    c->deadline_missed =
        joint.reader().RequestedDeadlineMissed() + wrench.reader().RequestedDeadlineMissed() +
        setpoint.reader().RequestedDeadlineMissed() + command_writer.OfferedDeadlineMissed();
    c->liveliness_lost = joint.reader().LivelinessLost() + wrench.reader().LivelinessLost() +
                         setpoint.reader().LivelinessLost();
  });
  runtime::CycleDriver driver(ctx, component, notifier);
  if (!component.AwaitPeers(30s)) return driver.PeerFailureStatus();

  ControllerCycle cycle({config.nominal, config.controller, config.hold});
  const auto period_ns = static_cast<std::uint64_t>(ctx.timing.h_s * 1e9);
  std::uint64_t last_wrench_seq = ~std::uint64_t{0};
  if (!lockstep) {
    // joint_io frozen or gone, or its encoder stream lost: no JointState comes, so no cycle
    // runs to notice. Checked every period between cycles: safe stop within max_age_periods +
    // event_limit + 1 periods of the last one.
    driver.CheckBetweenCycles(std::chrono::nanoseconds(period_ns), [&] {
      if (component.finished()) return;  // the task is over: silence is expected
      double t_last = 0, age = 0;
      {
        std::lock_guard<std::mutex> lock(notifier.mutex());
        if (!joint.box().LatestLocked()) return;
        t_last = joint.box().LatestLocked()->t_s;
        const runtime::Arrived<msg::JointState> last{*joint.box().LatestLocked(),
                                                     joint.box().ArrivalLocked()};
        age = last.AgePeriods(runtime::MonotonicNs(), period_ns, driver.paused_until_ns());
      }
      if (cycle.CheckJointStateSilence(age)) {
        component.SetModeAndLog(msg::Mode::kSafeStop,
                                ControllerSafeStopReason(t_last + age * ctx.timing.h_s,
                                                         InputEvent::kJointStateMissing));
      }
    });
  }
  return driver.RunOnInputs(
      [&](const msg::JointState& js, const runtime::Arrived<msg::Wrench>& w,
          const runtime::Arrived<msg::CartesianSetpoint>& sp) {
        const std::uint64_t now = runtime::MonotonicNs();
        ControllerCycleInput in = wire::ToControllerCycleInput(js, w.sample, sp.sample);
        if (!lockstep) {
          in.wrench_age_periods = w.AgePeriods(now, period_ns, driver.paused_until_ns());
          in.setpoint_age_periods = sp.AgePeriods(now, period_ns, driver.paused_until_ns());
          if (w.sample.header.seq != last_wrench_seq) {  // transport latency, each Wrench once
            last_wrench_seq = w.sample.header.seq;
            component.latency().Add((static_cast<double>(w.arrival_ns) -
                                     static_cast<double>(w.sample.header.stamp_ns)) /
                                    1e3);
          }
        }
        in.rearm_requested = component.TakeRearm();
        const ControllerCycleOutput out = cycle.Update(in);
        component.counters().samples_rejected += out.samples_rejected;
        component.counters().deadline_missed += out.deadline_missed;
        if (out.started && !component.finished()) {
          component.SetMode(msg::Mode::kRunning, "answering JointStates");
        }
        if (out.rearmed)
          component.SetModeAndLog(msg::Mode::kRunning, ControllerRearmReason(js.t_s));
        if (out.report_event) {
          runtime::Log(ctx.name,
                       "cycle " + std::to_string(js.header.seq) + ": " + InputEventName(out.event));
        }
        if (out.stopped) {
          component.SetModeAndLog(msg::Mode::kSafeStop,
                                  ControllerSafeStopReason(js.t_s, out.stop_reason));
        }
        if (!out.tau_Nm) return;  // refused: no answer, joint_io holds
        const msg::JointCommand cmd =
            wire::ToJointCommand(*out.tau_Nm, js, lockstep ? js.header.stamp_ns : now, ctx.name);
        command_writer.Write(cmd);
        state_writer.Write(wire::ToControllerState(out, cycle.config().controller.law, js, cmd));
        ++component.counters().cycles;
      },
      joint, wrench, setpoint);
}

}  // namespace

int main(int argc, char** argv) {
  return imp::runtime::RunProcess(
      argc, argv, {"impedance_controller", "imp_impedance_controller", kUsage},
      [](const imp::SystemFile& file, const imp::runtime::ProcessOptions& options) {
        // The law override is part of the configuration: its design check (eq. 33) runs here.
        return imp::LoadControllerProcessConfig(file, options.law);
      },
      Run);
}
