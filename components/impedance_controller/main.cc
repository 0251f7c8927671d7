// imp_impedance_controller: one cycle of the impedance controller per JointState.
//
// Subscribes  imp/joint_state (JointState), imp/wrench (Wrench), imp/cartesian_setpoint
//             (CartesianSetpoint) — periodic QoS, deadline offered and requested.
// Publishes   imp/joint_command (JointCommand, periodic QoS), imp/controller_state
//             (ControllerState, state QoS), imp/diagnostics.
// Lockstep: cycle k runs once JointState, Wrench and CartesianSetpoint of step k are all in.
// Wall: every new JointState runs a cycle with the newest Wrench and CartesianSetpoint; their
// age is checked each cycle (Fast DDS rounds deadline timers to whole milliseconds). The
// latency in its Diagnostics is the Wrench transport latency [us]: arrival here minus the
// force_sensor's stamp, each sample once (meaningful when both share one clock: one machine or
// emulated hosts; across real machines only with synchronised clocks).

#include <functional>
#include <mutex>
#include <string>

#include "imp/contract/topics.h"
#include "imp/safe_hold.h"
#include "impedance_controller/controller_messages.h"
#include "impedance_controller/impedance_controller.h"
#include "impedance_controller/input_guard.h"
#include "impedance_controller/process_config.h"
#include "runtime/component.h"
#include "runtime/mailbox.h"
#include "runtime/periodic_clock.h"
#include "wire/convert.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;
namespace tp = imp::transport;

constexpr const char* kUsage =
    "imp_impedance_controller: inverse-dynamics impedance control (eq. 14) with the PD (23),\n"
    "Tanh-D (24) or Hogan (25) acceleration; one cycle per JointState.";

int Run(runtime::ProcessContext& ctx, const ControllerProcessConfig& config) {
  const contract::QosProfile& qos = ctx.qos;
  const bool lockstep = ctx.options.clock == contract::ClockMode::kLockstep;
  runtime::Notifier notifier;
  runtime::Mailbox<msg::JointState> joint(&notifier);
  runtime::Mailbox<msg::Wrench> wrench(&notifier);
  runtime::Mailbox<msg::CartesianSetpoint> setpoint(&notifier);
  std::function<void(const msg::JointState&)> on_joint_state;  // set once running (wall)
  std::mutex on_joint_mutex;
  auto joint_reader = ctx.participant->CreateReader<msg::JointState>(
      contract::kJointState, qos.periodic, [&](const msg::JointState& m) {
        joint.Put(m);
        std::lock_guard<std::mutex> lock(on_joint_mutex);
        if (on_joint_state) on_joint_state(m);
      });
  auto wrench_reader = ctx.participant->CreateReader<msg::Wrench>(
      contract::kWrench, qos.periodic, [&](const msg::Wrench& m) { wrench.Put(m); });
  auto setpoint_reader = ctx.participant->CreateReader<msg::CartesianSetpoint>(
      contract::kCartesianSetpoint, qos.periodic,
      [&](const msg::CartesianSetpoint& m) { setpoint.Put(m); });
  auto command_writer =
      ctx.participant->CreateWriter<msg::JointCommand>(contract::kJointCommand, qos.periodic);
  auto state_writer =
      ctx.participant->CreateWriter<msg::ControllerState>(contract::kControllerState, qos.state);

  std::vector<runtime::PeerRequirement> peers = {
      {"JointState writer (joint_io)", [&] { return joint_reader.MatchedWriters() >= 1; }},
      {"Wrench writer (force_sensor)", [&] { return wrench_reader.MatchedWriters() >= 1; }},
      {"CartesianSetpoint writer (trajectory_generator)",
       [&] { return setpoint_reader.MatchedWriters() >= 1; }},
      {"JointCommand reader (joint_io)", [&] { return command_writer.MatchedReaders() >= 1; }}};
  if (lockstep) {  // simulated runs are always observed: nothing may be written to no one
    peers.push_back({"ControllerState reader (scorer or recorder)",
                     [&] { return state_writer.MatchedReaders() >= 1; }});
  }
  runtime::Component component(ctx, peers);
  component.SetStatusPoll([&](runtime::ComponentCounters* c) {
    c->deadline_missed =
        joint_reader.RequestedDeadlineMissed() + wrench_reader.RequestedDeadlineMissed() +
        setpoint_reader.RequestedDeadlineMissed() + command_writer.OfferedDeadlineMissed();
    c->liveliness_lost = joint_reader.LivelinessLost() + wrench_reader.LivelinessLost() +
                         setpoint_reader.LivelinessLost();
  });
  if (!component.AwaitPeers(30s)) return ctx.stop->requested() ? 0 : 1;

  ImpedanceController controller(config.nominal, config.controller);
  const Law law = config.controller.law;
  const std::uint64_t h_ns = static_cast<std::uint64_t>(ctx.timing.h_s * 1e9);
  std::mutex cycle_mutex;  // one cycle at a time; guards controller and component counters
  std::uint64_t last_wrench_seq = ~std::uint64_t{0};  // Wrench whose latency was recorded last

  // Read → update → write for one JointState with the newest Wrench and CartesianSetpoint.
  InputGuard guard(config.controller.guard);
  const auto report = [&](InputEvent e, std::uint64_t seq) {
    if (guard.rejected() <= 20) {
      runtime::Log(ctx.name, "cycle " + std::to_string(seq) + ": " + InputEventName(e));
    }
  };

  // Read → check → update → check → write for one JointState with the newest Wrench and
  // CartesianSetpoint. Invalid samples are counted and never used (no command: joint_io holds);
  // `controller.safety.event_limit` events in a row engage the safe hold until re-armed.
  const auto cycle = [&](const msg::JointState& js, const msg::Wrench& w,
                         const msg::CartesianSetpoint& sp, std::uint64_t wrench_arrival_ns,
                         std::uint64_t setpoint_arrival_ns) {
    component.StartCounting();
    const std::uint64_t now = runtime::MonotonicNs();
    const JointSample joint_sample = wire::FromMessage(js);
    const TaskReference reference = wire::FromMessage(sp);
    CycleInputs in = wire::ToCycleInputs(js, w, sp);
    if (!lockstep) {
      in.wrench_age_periods =
          static_cast<double>(now - wrench_arrival_ns) / static_cast<double>(h_ns);
      in.setpoint_age_periods =
          static_cast<double>(now - setpoint_arrival_ns) / static_cast<double>(h_ns);
      if (in.wrench_age_periods > 2.0) ++component.counters().deadline_missed;  // own check
      if (w.header.seq != last_wrench_seq) {
        last_wrench_seq = w.header.seq;
        component.latency().Add(
            (static_cast<double>(wrench_arrival_ns) - static_cast<double>(w.header.stamp_ns)) /
            1e3);
      }
    }
    const InputEvent input_event = guard.CheckInputs(in);
    if (input_event == InputEvent::kInvalidJointState ||
        input_event == InputEvent::kInvalidWrench || input_event == InputEvent::kInvalidSetpoint) {
      guard.Record(input_event);
      ++component.counters().samples_rejected;
      report(input_event, js.header.seq);
      return;
    }
    const ControllerOutput out = controller.Update({joint_sample, in.f_sensor_N, reference});
    const InputEvent outcome = input_event != InputEvent::kNone
                                   ? input_event
                                   : guard.CheckOutcome(out.f_e_N, out.error.xi, out.near_singular);
    const bool was_safe = guard.safe_stopped();
    if (component.mode() == contract::Mode::kReady && !component.finished()) {  // first answer
      component.SetMode(contract::Mode::kRunning, "answering JointStates");
    }
    if (component.TakeRearm() && was_safe) {
      guard.Rearm();
      const std::string why = "re-armed at t=" + std::to_string(js.t_s) + " s";
      component.SetMode(contract::Mode::kRunning, why);
      runtime::Log(ctx.name, why);
    }
    if (outcome != InputEvent::kNone) report(outcome, js.header.seq);
    const bool safe = guard.Record(outcome);
    if (safe && !was_safe) {
      const std::string why = std::string("safe stop at t=") + std::to_string(js.t_s) +
                              " s: " + InputEventName(guard.reason());
      component.SetMode(contract::Mode::kSafeStop, why);
      runtime::Log(ctx.name, why);
    }
    const Vec2 tau =
        safe ? SafeHoldTorque(config.nominal, config.hold.damping_Nms_rad, config.hold.tau_limit_Nm,
                              joint_sample.q_rad, joint_sample.qd_rad_s)
             : out.tau_Nm;
    msg::JointCommand cmd;
    cmd.header = wire::MakeHeader(js.header.seq, lockstep ? js.header.stamp_ns : now, ctx.name);
    cmd.answered_seq = js.header.seq;
    cmd.answered_stamp_ns = js.header.stamp_ns;
    cmd.tau_Nm = wire::ToArray(tau);
    command_writer.Write(cmd);
    msg::ControllerState state = wire::ToMessage(out, law, js.t_s);
    state.header = cmd.header;
    state.answered_seq = js.header.seq;
    state.tau_Nm = cmd.tau_Nm;
    state.mode =
        static_cast<std::uint8_t>(safe ? contract::Mode::kSafeStop : contract::Mode::kRunning);
    state_writer.Write(state);
    ++component.counters().cycles;
  };

  // Wall: the cycle runs on the middleware thread that delivers the JointState, which saves
  // two thread wake-ups per loop on the latency path.
  std::uint64_t cycles_done = 0;  // JointStates consumed
  if (!lockstep) {
    std::lock_guard<std::mutex> lock(on_joint_mutex);
    on_joint_state = [&](const msg::JointState& js) {
      const auto w = wrench.Latest();
      const auto sp = setpoint.Latest();
      if (!w || !sp) return;
      std::lock_guard<std::mutex> lock(cycle_mutex);
      cycle(js, *w, *sp, wrench.arrival_ns(), setpoint.arrival_ns());
    };
  }
  while (!ctx.stop->requested()) {
    if (!lockstep) {
      ctx.stop->WaitFor(100ms);
      std::lock_guard<std::mutex> lock(cycle_mutex);
      component.MaybePublish();
      continue;
    }
    msg::JointState js;
    msg::Wrench w;
    msg::CartesianSetpoint sp;
    const bool ready = notifier.WaitFor(
        [&] {
          if (ctx.stop->requested() || joint.CountLocked() <= cycles_done) return false;
          const auto& j = joint.LatestLocked();
          const auto& f = wrench.LatestLocked();
          const auto& s = setpoint.LatestLocked();
          if (!f || !s || f->header.seq != j->header.seq || s->header.seq != j->header.seq) {
            return false;
          }
          js = *j;
          w = *f;
          sp = *s;
          return true;
        },
        100ms);
    component.MaybePublish();
    if (!ready) continue;
    cycles_done = joint.count();
    cycle(js, w, sp, 0, 0);
  }
  {
    std::lock_guard<std::mutex> lock(on_joint_mutex);
    on_joint_state = nullptr;
  }
  component.LogSummary();
  return 0;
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
