// imp_plant: the simulated hardware — the nonlinear arm (eq. 5) against the wall (6), with the
// encoder and F/T sensor models of the chosen profile — as a process, so that joint_io and
// force_sensor run unchanged against it or against real devices.
//
// Subscribes  sim/actuator_command (ActuatorCommand, periodic QoS).
// Publishes   sim/plant_joints (PlantJoints), sim/plant_wrench (PlantWrench) — periodic QoS —
//             sim/plant_truth (PlantTruth, state QoS), imp/diagnostics.
// Starts on ModeCommand kRun; step k → k+1 once the torque answering sample k has arrived (a
// non-finite one is refused: the previous torque is held). In
// lockstep that is simulated time, for timing.duration_s; in wall mode joint_io's real-time
// clock paces it (one amplifier update per period), until stopped.
// Wall: the amplifiers' command watchdog, as real drives have one. Once commanded, no torque
// for plant.command_watchdog_s (default 0.1 s) brakes the arm: it moves on by its own clock,
// one period at a time, under τ = g(q) − D q̇ of the true arm (latched until the end; commands
// are ignored), reported as a safe stop in Diagnostics.

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

#include "experiment/system_config.h"
#include "imp/contract/topics.h"
#include "imp/safe_hold.h"
#include "plant/plant.h"
#include "runtime/cycle_driver.h"
#include "wire/convert.h"
#include "wire/inbound.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;
namespace tp = imp::transport;

constexpr const char* kUsage =
    "imp_plant: simulated 2-DOF direct-drive arm, wall and sensors (profile from plant.profile).";

/// The plant's configuration: the whole system's, and the amplifiers' command watchdog.
struct PlantProcessConfig {
  SystemConfig system;
  double command_watchdog_s = 0.1;  ///< `plant.command_watchdog_s`: 40 periods at h = 2.5 ms
};

PlantProcessConfig LoadPlantProcessConfig(const SystemFile& file,
                                          const runtime::ProcessOptions& options) {
  PlantProcessConfig c;
  c.system = LoadSystemConfig(file, options.profile, options.law);
  const ConfigNode plant = file.root()["plant"];
  c.command_watchdog_s = plant.GetDouble("command_watchdog_s", c.command_watchdog_s);
  // At least two periods (a command answers the sample before); at most a second.
  if (!(c.command_watchdog_s >= 2 * c.system.h_s && c.command_watchdog_s <= 1.0))
    plant["command_watchdog_s"].Fail("must be in [2 h, 1] s");
  return c;
}

std::string WatchdogReason(double t_s, double watchdog_s) {
  char why[128];  // the "safe stop at t=…" form the fault judge reads, on the plant's time
  std::snprintf(why, sizeof(why),
                "safe stop at t=%.4f s: amplifier command watchdog (no torque command for %.0f ms)",
                t_s, watchdog_s * 1e3);
  return why;
}

int Run(runtime::ProcessContext& ctx, const PlantProcessConfig& process) {
  const SystemConfig& config = process.system;
  runtime::Notifier notifier;
  runtime::CycleInput<msg::ActuatorCommand> actuators(ctx, notifier, contract::kActuatorCommand,
                                                      ctx.qos.periodic);
  auto joints_writer =
      ctx.participant->CreateWriter<msg::PlantJoints>(contract::kPlantJoints, ctx.qos.periodic);
  auto wrench_writer =
      ctx.participant->CreateWriter<msg::PlantWrench>(contract::kPlantWrench, ctx.qos.periodic);
  auto truth_writer =
      ctx.participant->CreateWriter<msg::PlantTruth>(contract::kPlantTruth, ctx.qos.state);
  runtime::Component component(
      ctx,
      {runtime::ReadersMatched(ctx, "encoder reader (joint_io)", joints_writer, 1),
       runtime::ReadersMatched(
           ctx, "F/T reader (force_sensor, or imp_netft_emulator for --device netft)",
           wrench_writer, 1),
       runtime::ReadersMatched(ctx, "ground-truth readers", truth_writer, 0),
       {"actuator writer (joint_io)", [&] { return actuators.reader().MatchedWriters() >= 1; }}});
  component.SetStatusPoll([&](runtime::ComponentCounters* c) {
    c->deadline_missed = actuators.reader().RequestedDeadlineMissed();
  });
  runtime::CycleDriver driver(ctx, component, notifier);
  if (!component.AwaitPeers(30s) || !component.AwaitRun()) return driver.PeerFailureStatus();

  const JointReference start = config.trajectory.Evaluate(0.0);
  Plant plant(config.plant, start.q_rad + config.initial_offset_rad, start.qd_rad_s);
  const double h = config.h_s;
  const auto steps = static_cast<std::uint64_t>(std::llround(config.duration_s / h));
  std::uint64_t k = 0;
  Vec2 tau = Vec2::Zero();
  // Sensors at t_k, in the in-process reproduction's order; or, in lockstep once the task is
  // over, idle until stopped.
  const auto write_sensors = [&] {
    if (driver.lockstep() && k >= steps) {
      component.SetMode(msg::Mode::kReady, "task finished");
      while (!ctx.stop->WaitFor(500ms)) component.Publish();
      return;
    }
    const double t = static_cast<double>(k) * h;
    msg::PlantWrench wrench = wire::ToMessage(plant.ReadForceTorque(), t);
    msg::PlantJoints joints = wire::ToMessage(plant.ReadJoints(), t);
    msg::PlantTruth truth;
    truth.t_s = t;
    truth.q_rad = wire::ToArray(plant.q());
    truth.qd_rad_s = wire::ToArray(plant.qd());
    truth.x_m = wire::ToArray(plant.x());
    truth.f_e_N = wire::ToArray(plant.ContactForceNow());
    truth.tau_Nm = wire::ToArray(tau);
    wrench.header = joints.header = truth.header =
        wire::MakeHeader(k, wire::SimStampNs(k, h), ctx.name);
    truth_writer.Write(truth);
    wrench_writer.Write(wrench);
    joints_writer.Write(joints);
  };
  write_sensors();
  // The torque answering sample k. Lockstep: however long it takes. Wall: joint_io's clock
  // paces the plant, one period per amplifier update, as the real arm moves on between
  // encoder samples. A non-finite torque is refused and counted: the amplifiers hold the
  // previous one.
  const auto answered = [&] {
    const auto& a = actuators.box().LatestLocked();
    if (!a || a->answered_seq != k) return false;
    if (wire::ValidActuatorCommand(*a)) {
      tau = wire::ToVec2(a->tau_Nm);
    } else {
      ++component.counters().samples_rejected;
    }
    return true;
  };
  const auto step = [&] {
    plant.Step(tau, h);
    ++component.counters().cycles;
    ++k;
    write_sensors();
  };
  if (driver.lockstep()) {
    driver.RunEachStep(
        [&](std::chrono::nanoseconds timeout) { return notifier.WaitFor(answered, timeout); },
        step);
    return 0;
  }
  // Wall: the command watchdog runs from the first torque command on.
  const auto watchdog_ns = static_cast<std::uint64_t>(process.command_watchdog_s * 1e9);
  const auto period_ns = static_cast<std::uint64_t>(h * 1e9);
  const SafeHoldConfig hold;
  std::optional<runtime::PeriodicClock> brake_clock;  // engaged: the arm's own pace
  std::uint64_t last_command_ns = 0;
  driver.RunEachStep(
      [&](std::chrono::nanoseconds timeout) {
        if (brake_clock) {
          brake_clock->WaitNext();  // an overrun only re-phases the arm's own clock
          return true;
        }
        const std::uint64_t now = runtime::MonotonicNs();
        const auto wait =
            last_command_ns == 0
                ? timeout
                : std::min<std::chrono::nanoseconds>(
                      timeout, std::chrono::nanoseconds(last_command_ns + watchdog_ns > now
                                                            ? last_command_ns + watchdog_ns - now
                                                            : 0));
        if (notifier.WaitFor(answered, wait)) {
          last_command_ns = runtime::MonotonicNs();
          return true;
        }
        if (last_command_ns == 0 || runtime::MonotonicNs() < last_command_ns + watchdog_ns)
          return false;
        // Until now the arm ran on under its last torque, as a real one does while its
        // amplifiers wait: those periods first (their samples go out as ever), then the brake.
        const auto waited = (runtime::MonotonicNs() - last_command_ns) / period_ns;
        for (std::uint64_t i = 1; i < waited && !ctx.stop->requested(); ++i) step();
        brake_clock.emplace(period_ns);
        const std::string why =
            WatchdogReason(static_cast<double>(k) * h, process.command_watchdog_s);
        if (component.finished()) {
          runtime::Log(ctx.name, "after the task: " + why.substr(why.find(": ") + 2));
        } else {
          component.SetModeAndLog(msg::Mode::kSafeStop, why);
        }
        return true;
      },
      [&] {
        if (brake_clock)
          tau = SafeHoldTorque(config.plant.arm, hold.damping_Nms_rad, config.plant.tau_limit_Nm,
                               plant.q(), plant.qd());
        step();
      });
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The simulated hardware is the one process that needs the whole system (the true arm is the
  // nominal one perturbed by the profile, its actuators joint_io's): it loads the composition.
  return imp::runtime::RunProcess(argc, argv, {"plant", "imp_plant", kUsage},
                                  LoadPlantProcessConfig, Run);
}
