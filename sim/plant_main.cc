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

#include "experiment/system_config.h"
#include "imp/contract/topics.h"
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

int Run(runtime::ProcessContext& ctx, const SystemConfig& config) {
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
      {{"encoder reader (joint_io)", [&] { return joints_writer.MatchedReaders() >= 1; }},
       {"F/T reader (force_sensor, or imp_netft_emulator for --device netft)",
        [&] { return wrench_writer.MatchedReaders() >= 1; }},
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
      component.SetMode(contract::Mode::kReady, "task finished");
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
  driver.RunEachStep(
      [&](std::chrono::nanoseconds timeout) {
        return notifier.WaitFor(
            [&] {
              const auto& a = actuators.box().LatestLocked();
              if (!a || a->answered_seq != k) return false;
              if (wire::ValidActuatorCommand(*a)) {
                tau = wire::ToVec2(a->tau_Nm);
              } else {
                ++component.counters().samples_rejected;
              }
              return true;
            },
            timeout);
      },
      [&] {
        plant.Step(tau, h);
        ++component.counters().cycles;
        ++k;
        write_sensors();
      });
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // The simulated hardware is the one process that needs the whole system (the true arm is the
  // nominal one perturbed by the profile, its actuators joint_io's): it loads the composition.
  return imp::runtime::RunProcess(
      argc, argv, {"plant", "imp_plant", kUsage},
      [](const imp::SystemFile& file, const imp::runtime::ProcessOptions& options) {
        return imp::LoadSystemConfig(file, options.profile, options.law);
      },
      Run);
}
