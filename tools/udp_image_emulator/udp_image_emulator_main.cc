// imp_udp_image_emulator: an I/O box speaking the UDP process image of docs/hardware.md
// (joint_io/udp_image/process_image.h), whose encoders and amplifiers are the simulated
// plant's: each PlantJoints sample becomes one input frame to the host that last sent an
// output frame, and each output frame answering the newest input frame becomes the
// ActuatorCommand of that plant sample, so the simulated rig runs through joint_io's udp_image
// plug-in over real UDP. With the amplifiers off (never enabled, or the box's watchdog) no
// setpoint goes out: the drives' holding brakes hold the arm, which the simulated drive models
// by braking when its commands stop (plant.command_watchdog_s). Before the plant's first sample it
// sends a status-only frame every 100 ms (what the driver's self-check reads). Faults from the
// command line, at T s of wall time since the plant's first sample (imp_run's run command, within a
// period).
//
// Subscribes  sim/plant_joints (PlantJoints, periodic QoS).
// Publishes   sim/actuator_command (ActuatorCommand, periodic QoS).
// UDP         binds joint_io.device.params address:port of the configuration (--bind, --port).

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>

#include "imp/contract/topics.h"
#include "joint_io/process_config.h"
#include "netft_emulator/emulator_shell.h"
#include "netft_emulator/udp_socket.h"
#include "runtime/cli.h"
#include "runtime/periodic_clock.h"
#include "runtime/process.h"
#include "udp_image_emulator/image_faults.h"
#include "wire/convert.h"

namespace {

using namespace imp;

constexpr const char* kUsage =
    "imp_udp_image_emulator: an I/O box (UDP process image) whose encoders and amplifiers are\n"
    "the simulated plant's, with injectable faults. Fault times T are seconds of wall time since\n"
    "the plant's first sample (in a run of imp_run: its run command, within a period).";

struct EmulatorOptions {
  tools::BoxOptions box;  ///< Defaults: joint_io.device.params (127.0.0.1, 34980).
  double watchdog_ms = 50;
  tools::ImageFaultTexts faults;
};

struct EmulatorConfig {
  tools::ImageBoxConfig box;
  std::string address;
  int port = 0;
};

int Run(runtime::ProcessContext& ctx, const EmulatorOptions& o, const EmulatorConfig& config) {
  const int fd = tools::BindUdpSocket(config.address, config.port);
  std::mutex mutex;
  tools::ImageBox box(config.box);
  sockaddr_in host{};
  bool have_host = false;
  tools::BoxClock clock;  // the plant's first sample: the faults' time 0
  const auto send = [&](const tools::ImageBox::Input& frame) {
    sendto(fd, frame.data(), frame.size(), MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&host),
           sizeof(host));
  };
  auto writer = ctx.participant->CreateWriter<msg::ActuatorCommand>(contract::kActuatorCommand,
                                                                    ctx.qos.periodic);
  auto reader = ctx.participant->CreateReader<msg::PlantJoints>(
      contract::kPlantJoints, ctx.qos.periodic, [&](const msg::PlantJoints& m) {
        std::lock_guard<std::mutex> lock(mutex);
        clock.Start();
        const auto frame = box.OnSample(clock.t_s(), m.header.seq, wire::FromMessage(m));
        if (frame && have_host) send(*frame);
      });
  runtime::Log(ctx.name, "process image box on " + config.address + ":" +
                             std::to_string(config.port) + " (seed " + std::to_string(o.box.seed) +
                             ")");
  std::uint8_t buffer[64];
  std::uint64_t last_status_ns = 0;
  while (!ctx.stop->requested()) {
    sockaddr_in from{};
    const auto size = tools::ReceiveDatagram(fd, buffer, sizeof(buffer), 5, &from);
    std::lock_guard<std::mutex> lock(mutex);
    box.Tick(clock.t_s());
    const std::uint64_t now = runtime::MonotonicNs();
    if (!clock.started() && have_host && now - last_status_ns > 100'000'000) {
      send(box.StatusFrame(0.0));  // the cycle has not started: status only
      last_status_ns = now;
    }
    if (!size) continue;
    const auto torque = box.OnOutput(buffer, *size, clock.t_s());
    if (box.counters().outputs > 0) {
      host = from;  // the box answers whoever drives it
      have_host = true;
    }
    if (!torque) continue;
    msg::ActuatorCommand c;
    c.header = wire::MakeHeader(torque->plant_seq, 0, ctx.name);
    c.answered_seq = torque->plant_seq;
    c.tau_Nm = wire::ToArray(torque->tau_Nm);
    writer.Write(c);
  }
  const tools::ImageBoxCounters c = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return box.counters();
  }();
  char line[320];
  std::snprintf(
      line, sizeof(line),
      "samples=%llu sent=%llu dropped=%llu stalled=%llu status_frames=%llu "
      "outputs=%llu bad_outputs=%llu stale_outputs=%llu watchdog_trips=%llu disabled_outputs=%llu",
      static_cast<unsigned long long>(c.samples), static_cast<unsigned long long>(c.sent),
      static_cast<unsigned long long>(c.dropped), static_cast<unsigned long long>(c.stalled),
      static_cast<unsigned long long>(c.status_frames), static_cast<unsigned long long>(c.outputs),
      static_cast<unsigned long long>(c.bad_outputs),
      static_cast<unsigned long long>(c.stale_outputs),
      static_cast<unsigned long long>(c.watchdog_trips),
      static_cast<unsigned long long>(c.disabled_outputs));
  runtime::Log(ctx.name, line);
  close(fd);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  EmulatorOptions o;
  tools::ImageFaults faults;
  runtime::ProcessSpec spec{"udp_image_emulator", "imp_udp_image_emulator", kUsage};
  spec.add_options = [&](CLI::App& app) {
    tools::AddBoxOptions(app, o.box, "joint_io.device.params");
    app.add_option("--watchdog-ms", o.watchdog_ms,
                   "enabled and no output frame for MS ms: amplifiers off (default 50)")
        ->check(CLI::Range(1.0, 10000.0));
    app.add_option("--drop", o.faults.drop, "lose each input frame with probability P [%]");
    app.add_option("--stall", o.faults.stall, "MS@T: send no input frame for MS ms from T s on");
    app.add_option("--estop", o.faults.estop, "T[:MS]: the e-stop chain open from T s (for MS ms)");
    app.add_option("--amp-fault", o.faults.amp_fault,
                   "T[:MS]: an amplifier fault from T s (for MS ms; latched until a fault reset)");
    app.add_option("--encoder-error", o.faults.encoder_error,
                   "T[:MS]: encoder 1 reports an error from T s (for MS ms; latched)");
  };
  spec.check = [&](const runtime::ProcessOptions&) {
    faults = tools::ParseImageFaults(o.faults, static_cast<std::uint32_t>(o.box.seed));
  };
  return runtime::RunProcess(
      argc, argv, spec,
      [&](const SystemFile& file, const runtime::ProcessOptions&) {
        const JointDeviceConfig device = LoadJointIoProcessConfig(file, ".").device;
        EmulatorConfig c;
        c.address = "127.0.0.1";
        c.port = 34980;
        double counts_per_rev = 1048576;
        if (device.params) {  // the plug-in's own params, read as it reads them
          c.address = device.params->GetString("address", c.address);
          c.port = device.params->GetInt("port", c.port);
          counts_per_rev = device.params->GetDouble("counts_per_rev", counts_per_rev);
        }
        if (!o.box.bind.empty()) c.address = o.box.bind;
        if (o.box.port != 0) c.port = o.box.port;
        c.box.counts_per_rad = counts_per_rev / (2 * M_PI);
        c.box.watchdog_s = o.watchdog_ms * 1e-3;
        c.box.faults = faults;
        return c;
      },
      [&](runtime::ProcessContext& ctx, const EmulatorConfig& config) {
        return Run(ctx, o, config);
      });
}
