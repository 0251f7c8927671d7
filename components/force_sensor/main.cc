// imp_force_sensor: the sensor host's acquisition process. Reads the F/T device, removes the
// start-up bias, checks Table 2's range and publishes the wrench.
//
// Publishes   imp/wrench (Wrench, periodic QoS), imp/diagnostics.
// Device      the simulated sensor (sim/plant_wrench); a driver for a real ATI card would
//             replace the reader below.
// Lockstep: one Wrench per device sample, with its sequence number. Wall: at timing.h_s.

#include "force_sensor/force_sensor.h"
#include "force_sensor/process_config.h"
#include "imp/contract/topics.h"
#include "runtime/component.h"
#include "runtime/mailbox.h"
#include "runtime/periodic_clock.h"
#include "wire/convert.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;
namespace tp = imp::transport;

constexpr const char* kUsage =
    "imp_force_sensor: F/T acquisition with bias removal and range check (Table 2).";

int Run(runtime::ProcessContext& ctx, const ForceSensorConfig& config) {
  const contract::QosProfile& qos = ctx.qos;
  const bool lockstep = ctx.options.clock == contract::ClockMode::kLockstep;
  runtime::Notifier notifier;
  runtime::Mailbox<msg::PlantWrench> raw(&notifier);
  auto device = ctx.participant->CreateReader<msg::PlantWrench>(
      contract::kPlantWrench, qos.periodic, [&](const msg::PlantWrench& m) { raw.Put(m); });
  auto writer = ctx.participant->CreateWriter<msg::Wrench>(contract::kWrench, qos.periodic);
  runtime::Component component(
      ctx, {{"F/T device (sim/plant_wrench)", [&] { return device.MatchedWriters() >= 1; }},
            {"Wrench reader (controller)", [&] { return writer.MatchedReaders() >= 1; }}});
  component.SetStatusPoll([&](runtime::ComponentCounters* c) {
    c->deadline_missed = device.RequestedDeadlineMissed() + writer.OfferedDeadlineMissed();
  });
  if (!component.AwaitPeers(30s)) return ctx.stop->requested() ? 0 : 1;
  if (!lockstep) {
    // The sensor streams once its device does (the plant starts on the run command), not on
    // the run command itself: that crosses the link to the sensor host and, lost there, would
    // leave the controller without force feedback while the arm moves (seen: 3 s over 20 % loss).
    while (!notifier.WaitFor([&] { return raw.CountLocked() > 0; }, 20ms)) {
      if (ctx.stop->requested()) return 0;
      component.MaybePublish();
    }
    component.SetMode(contract::Mode::kRunning, "F/T device streaming");
  }

  ForceSensorProcessor sensor(config);
  const double h = ctx.timing.h_s;
  runtime::PeriodicClock clock(static_cast<std::uint64_t>(h * 1e9));
  std::uint64_t seen = 0, n = 0;
  while (!ctx.stop->requested()) {
    msg::PlantWrench sample;
    bool have = false;
    if (lockstep) {
      have = notifier.WaitFor(
          [&] {
            if (raw.CountLocked() <= seen) return false;
            sample = *raw.LatestLocked();
            return true;
          },
          100ms);
      if (have) seen = raw.count();
    } else {
      if (!clock.WaitNext()) ++component.counters().overruns;
      if (auto latest = raw.Latest()) {
        sample = *latest;
        have = true;
      }
    }
    component.MaybePublish();
    if (!have) continue;
    component.StartCounting();
    const WrenchSample processed = sensor.Update(wire::FromMessage(sample));
    if (!processed.in_range) ++component.counters().samples_rejected;
    msg::Wrench msg = wire::ToMessage(processed);
    msg.ft_sequence = static_cast<std::uint32_t>(sample.header.seq);  // the device's counter
    const std::uint64_t seq = lockstep ? sample.header.seq : n++;
    msg.header = wire::MakeHeader(seq, lockstep ? wire::SimStampNs(seq, h) : runtime::MonotonicNs(),
                                  ctx.name);
    writer.Write(msg);
    ++component.counters().cycles;
  }
  component.LogSummary();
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
