// imp_force_sensor: the sensor host's acquisition process. Reads the F/T device, removes the
// start-up bias, checks Table 2's range and publishes the wrench.
//
// Publishes   imp/wrench (Wrench, periodic QoS), imp/diagnostics.
// Device      the simulated sensor (sim/plant_wrench); a driver for a real ATI card would
//             replace the reader below.
// Lockstep: one Wrench per device sample, with its sequence number. Wall: at timing.h_s.

#include "force_sensor/force_sensor.h"
#include "force_sensor/process_config.h"
#include "runtime/cycle_driver.h"
#include "wire/convert.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;
namespace tp = imp::transport;

constexpr const char* kUsage =
    "imp_force_sensor: F/T acquisition with bias removal and range check (Table 2).";

int Run(runtime::ProcessContext& ctx, const ForceSensorConfig& config) {
  runtime::Notifier notifier;
  runtime::CycleInput<msg::PlantWrench> device(ctx, notifier, contract::kPlantWrench,
                                               ctx.qos.periodic);
  auto writer = ctx.participant->CreateWriter<msg::Wrench>(contract::kWrench, ctx.qos.periodic);
  runtime::Component component(
      ctx,
      {{"F/T device (sim/plant_wrench)", [&] { return device.reader().MatchedWriters() >= 1; }},
       {"Wrench reader (controller)", [&] { return writer.MatchedReaders() >= 1; }}});
  component.SetStatusPoll([&](runtime::ComponentCounters* c) {
    c->deadline_missed = device.reader().RequestedDeadlineMissed() + writer.OfferedDeadlineMissed();
  });
  runtime::CycleDriver driver(ctx, component, notifier);
  if (!component.AwaitPeers(30s)) return driver.PeerFailureStatus();
  if (!driver.lockstep()) {
    // The sensor streams once its device does (the plant starts on the run command), not on
    // the run command itself: that crosses the link to the sensor host and, lost there, would
    // leave the controller without force feedback while the arm moves (seen: 3 s over 20 % loss).
    while (!notifier.WaitFor([&] { return device.box().CountLocked() > 0; }, 20ms)) {
      if (ctx.stop->requested()) return 0;
      component.MaybePublish();
    }
    component.SetMode(contract::Mode::kRunning, "F/T device streaming");
  }

  ForceSensorProcessor sensor(config);
  const double h = ctx.timing.h_s;
  std::uint64_t n = 0;  // wall: own sample count
  const auto cycle = [&](const msg::PlantWrench& sample) {
    const WrenchSample processed = sensor.Update(wire::FromMessage(sample));
    if (!processed.in_range) ++component.counters().samples_rejected;
    msg::Wrench msg = wire::ToMessage(processed);
    msg.ft_sequence = static_cast<std::uint32_t>(sample.header.seq);  // the device's counter
    const std::uint64_t seq = driver.lockstep() ? sample.header.seq : n++;
    const std::uint64_t stamp =
        driver.lockstep() ? wire::SimStampNs(seq, h) : runtime::MonotonicNs();
    msg.header = wire::MakeHeader(seq, stamp, ctx.name);
    writer.Write(msg);
    ++component.counters().cycles;
  };
  if (driver.lockstep()) {
    driver.RunOnInputs(cycle, device);
  } else {
    driver.RunEveryPeriod(static_cast<std::uint64_t>(h * 1e9), cycle, device);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return imp::runtime::RunProcess(
      argc, argv, {"force_sensor", "imp_force_sensor", kUsage},
      [](const imp::SystemFile& file, const imp::runtime::ProcessOptions&) {
        return imp::LoadForceSensorConfig(file);
      },
      Run);
}
