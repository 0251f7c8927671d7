// imp_force_sensor: the sensor host's acquisition process. Reads the F/T device, removes the
// start-up bias, checks Table 2's range and publishes the wrench.
//
// Publishes   imp/wrench (Wrench, periodic QoS), imp/diagnostics (device samples lost and
//             transport deadline misses in deadline_missed, unusable device records in
//             samples_rejected; the device's own breakdown in the log at exit).
// Device      force_sensor.device (or --device): `sim`, the plant's sensor model
//             (sim/plant_wrench); `netft`, an ATI Net F/T over RDT (UDP, netft_device.h).
// Lockstep (sim only): one Wrench per device sample, with its sequence number. Wall: at
// timing.h_s, the newest device sample while it is younger than stale_after_ms; a stale device
// publishes nothing, and the controller's age check holds the arm.

#include <cstdio>
#include <memory>

#include "force_sensor/force_sensor.h"
#include "force_sensor/ft_freshness.h"
#include "force_sensor/netft_device.h"
#include "force_sensor/plant_ft_device.h"
#include "force_sensor/process_config.h"
#include "imp/cli/checks.h"
#include "runtime/cycle_driver.h"
#include "wire/convert.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;
namespace tp = imp::transport;

constexpr const char* kUsage =
    "imp_force_sensor: F/T acquisition with bias removal and range check (Table 2).";

std::unique_ptr<ForceTorqueDevice> MakeDevice(runtime::ProcessContext& ctx,
                                              const FtDeviceConfig& config) {
  if (config.kind == FtDeviceKind::kNetFt) return std::make_unique<NetFtDevice>(config.netft);
  return std::make_unique<PlantFtDevice>(*ctx.participant, ctx.qos);
}

std::string DeviceSummary(const ForceTorqueDevice& device, const FtDeviceStatus& s) {
  char line[320];
  std::snprintf(
      line, sizeof(line),
      "%s: samples=%llu lost=%llu duplicated=%llu reordered=%llu malformed=%llu "
      "status_errors=%llu restarts=%llu last_status=0x%08x",
      device.Describe().c_str(), static_cast<unsigned long long>(s.samples),
      static_cast<unsigned long long>(s.lost), static_cast<unsigned long long>(s.duplicated),
      static_cast<unsigned long long>(s.reordered), static_cast<unsigned long long>(s.malformed),
      static_cast<unsigned long long>(s.status_errors), static_cast<unsigned long long>(s.restarts),
      s.last_status);
  return line;
}

int Run(runtime::ProcessContext& ctx, const ForceSensorProcessConfig& config) {
  const std::unique_ptr<ForceTorqueDevice> device = MakeDevice(ctx, config.device);
  auto writer = ctx.participant->CreateWriter<msg::Wrench>(contract::kWrench, ctx.qos.periodic);
  runtime::Notifier notifier;  // the driver's; the device has its own
  runtime::Component component(
      ctx, {{device->Describe(), [&] { return device->Ready(); }},
            runtime::ReadersMatched(ctx, "Wrench reader (controller)", writer, 1)});
  std::uint64_t restarts_logged = 0;
  component.SetStatusPoll([&](runtime::ComponentCounters* c) {
    const FtDeviceStatus s = device->Status();
    c->deadline_missed = s.deadline_missed + s.lost + writer.OfferedDeadlineMissed();
    c->samples_rejected = s.refused;
    if (s.restarts > restarts_logged) {
      restarts_logged = s.restarts;
      runtime::Log(ctx.name, device->Describe() + " restarted (its sequence went back), " +
                                 std::to_string(s.restarts) + " so far");
    }
  });
  runtime::CycleDriver driver(ctx, component, notifier);
  if (!component.AwaitPeers(30s)) return driver.PeerFailureStatus();
  device->Start();
  if (!driver.lockstep()) {
    // The sensor streams once its device does (the plant starts on the run command), not on
    // the run command itself: that crosses the link to the sensor host and, lost there, would
    // leave the controller without force feedback while the arm moves (seen: 3 s over 20 % loss).
    while (!device->WaitNext(0, 20ms)) {
      if (ctx.stop->requested()) return 0;
      component.MaybePublish();
    }
    component.SetMode(msg::Mode::kRunning, "F/T device streaming");
  }

  ForceSensorProcessor sensor(config.sensor);
  FtFreshness freshness(static_cast<std::uint64_t>(config.device.stale_after_ms * 1e6));
  const double h = ctx.timing.h_s;
  std::uint64_t n = 0;  // wall: own sample count
  std::optional<FtSample> sample;
  const auto publish = [&] {
    const WrenchSample processed = sensor.Update(sample->raw);
    if (!processed.in_range) ++component.counters().samples_rejected;
    msg::Wrench msg = wire::ToMessage(processed);
    msg.ft_sequence = static_cast<std::uint32_t>(sample->seq);  // the device's counter
    const std::uint64_t seq = driver.lockstep() ? sample->seq : n++;
    const std::uint64_t stamp =
        driver.lockstep() ? wire::SimStampNs(seq, h) : runtime::MonotonicNs();
    msg.header = wire::MakeHeader(seq, stamp, ctx.name);
    writer.Write(msg);
    ++component.counters().cycles;
  };
  if (driver.lockstep()) {
    std::uint64_t seen = 0;  // device samples consumed
    driver.RunEachStep(
        [&](std::chrono::nanoseconds timeout) {
          sample = device->WaitNext(seen, timeout);
          if (sample) seen = sample->delivered;
          return sample.has_value();
        },
        publish);
  } else {
    driver.RunPeriodic(
        static_cast<std::uint64_t>(h * 1e9),
        [&] { return (sample = device->Latest()).has_value(); },
        [&] {
          const FreshnessDecision d = freshness.Judge(sample->arrival_ns, runtime::MonotonicNs());
          if (d.became_stale) {
            char why[96];
            std::snprintf(why, sizeof(why), ": no sample for %.1f ms: stale, Wrench withheld",
                          config.device.stale_after_ms);
            runtime::Log(ctx.name, device->Describe() + why);
          }
          if (d.recovered) runtime::Log(ctx.name, device->Describe() + ": streaming again");
          if (!d.publish) {
            ++component.counters().deadline_missed;  // a period without a usable sample
            return;
          }
          publish();
        });
  }
  device->Stop();
  runtime::Log(ctx.name, DeviceSummary(*device, device->Status()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string device_override;
  imp::runtime::ProcessSpec spec{"force_sensor", "imp_force_sensor", kUsage};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--device", device_override,
                   "F/T device: sim (the plant's sensor) or netft (ATI Net F/T over RDT); "
                   "default force_sensor.device")
        ->check(
            imp::cli::ParsedBy([](const std::string& v) { imp::ParseFtDeviceKind(v); }, "DEVICE"));
  };
  return imp::runtime::RunProcess(
      argc, argv, spec,
      [&](const imp::SystemFile& file, const imp::runtime::ProcessOptions& options) {
        imp::ForceSensorProcessConfig c = imp::LoadForceSensorProcessConfig(file, device_override);
        if (c.device.kind == imp::FtDeviceKind::kNetFt &&
            options.clock == imp::contract::ClockMode::kLockstep) {
          throw imp::Error(options.config_path +
                           ": force_sensor.device netft streams in wall time: run with --clock "
                           "wall (lockstep needs the simulated device)");
        }
        return c;
      },
      Run);
}
