// imp_netft_emulator: an ATI Net F/T box on a UDP port, byte-exact to RDT (force_sensor/rdt.h),
// whose gauges read the simulated plant's sensor: each PlantWrench becomes one record (to the
// client that sent the last start request), so the simulated rig runs through the real driver
// over real UDP. Faults from the command line (netft_box.h): loss, duplicates, reordering, a
// stall, saturation, a status error bit, a reboot, at T s of wall time since the plant's first
// sample: in a run, the run command (imp_run --at T:true marks the same instant for its judge).
//
// Subscribes  sim/plant_wrench (PlantWrench, periodic QoS).
// UDP         binds force_sensor.netft.address:port of the configuration (--bind, --port).

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>

#include "force_sensor/process_config.h"
#include "imp/contract/topics.h"
#include "netft_emulator/emulator_shell.h"
#include "netft_emulator/fault_options.h"
#include "netft_emulator/udp_socket.h"
#include "runtime/cli.h"
#include "runtime/periodic_clock.h"
#include "runtime/process.h"
#include "wire/convert.h"

namespace {

using namespace imp;

constexpr const char* kUsage =
    "imp_netft_emulator: an ATI Net F/T box (RDT over UDP) serving the plant's simulated wrench,\n"
    "with injectable faults. Fault times T are seconds of wall time since the plant's first\n"
    "sample (in a run of imp_run: its run command, within a period).";

struct EmulatorOptions {
  tools::BoxOptions box;
  tools::FaultTexts faults;
};

int Run(runtime::ProcessContext& ctx, const EmulatorOptions& o, const tools::BoxConfig& box_config,
        const std::string& address, int port) {
  const int fd = tools::BindUdpSocket(address, port);
  std::mutex mutex;
  tools::NetFtBox box(box_config);
  sockaddr_in client{};
  bool have_client = false;
  tools::BoxClock clock;  // the plant's first sample: the faults' time 0
  std::vector<tools::NetFtBox::Datagram> out;
  auto reader = ctx.participant->CreateReader<msg::PlantWrench>(
      contract::kPlantWrench, ctx.qos.periodic, [&](const msg::PlantWrench& m) {
        std::lock_guard<std::mutex> lock(mutex);
        clock.Start();
        box.OnSample(clock.t_s(), wire::FromMessage(m), &out);
        if (!have_client) return;
        for (const auto& d : out) {
          sendto(fd, d.data(), d.size(), MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&client),
                 sizeof(client));
        }
      });
  runtime::Log(ctx.name, "Net F/T box on " + address + ":" + std::to_string(port) + " (seed " +
                             std::to_string(o.box.seed) + ")");
  std::uint8_t buffer[64];
  while (!ctx.stop->requested()) {
    sockaddr_in from{};
    const auto size = tools::ReceiveDatagram(fd, buffer, sizeof(buffer), 50, &from);
    if (!size) continue;
    std::lock_guard<std::mutex> lock(mutex);
    if (box.OnRequest(buffer, *size, clock.t_s())) {
      client = from;  // a box streams to whoever asked last
      have_client = true;
    }
  }
  const tools::BoxCounters c = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    return box.counters();
  }();
  char line[320];
  std::snprintf(
      line, sizeof(line),
      "requests=%llu bad_requests=%llu biases=%llu records=%llu sent=%llu dropped=%llu "
      "duplicated=%llu reordered=%llu stalled=%llu restarts=%llu",
      static_cast<unsigned long long>(c.requests), static_cast<unsigned long long>(c.bad_requests),
      static_cast<unsigned long long>(c.biases), static_cast<unsigned long long>(c.records),
      static_cast<unsigned long long>(c.sent), static_cast<unsigned long long>(c.dropped),
      static_cast<unsigned long long>(c.duplicated), static_cast<unsigned long long>(c.reordered),
      static_cast<unsigned long long>(c.stalled), static_cast<unsigned long long>(c.restarts));
  runtime::Log(ctx.name, line);
  close(fd);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  EmulatorOptions o;
  tools::BoxFaults faults;
  runtime::ProcessSpec spec{"netft_emulator", "imp_netft_emulator", kUsage};
  spec.add_options = [&](CLI::App& app) {
    tools::AddBoxOptions(app, o.box, "force_sensor.netft");
    app.add_option("--drop", o.faults.drop, "lose each record with probability P [%]");
    app.add_option("--duplicate", o.faults.duplicate,
                   "send each record twice with probability P [%]");
    app.add_option("--reorder", o.faults.reorder,
                   "hold each record back behind the next with probability P [%]");
    app.add_option("--stall", o.faults.stall, "MS@T: send nothing for MS ms from T s on");
    app.add_option("--saturate", o.faults.saturate,
                   "T[:MS]: every gauge beyond full scale from T s (for MS ms)");
    app.add_option("--error-bit", o.faults.error_bit,
                   "BITS@T[:MS]: status word BITS (e.g. 0x80000000) from T s (for MS ms)");
    app.add_option("--restart", o.faults.restart,
                   "T[:MS]: the box reboots at T s, silent for MS ms (default 100), then streams "
                   "only when asked again");
  };
  spec.check = [&](const runtime::ProcessOptions&) {
    faults = tools::ParseFaults(o.faults, static_cast<std::uint32_t>(o.box.seed));
  };
  return runtime::RunProcess(
      argc, argv, spec,
      [&](const SystemFile& file, const runtime::ProcessOptions&) {
        const ForceSensorProcessConfig c = LoadForceSensorProcessConfig(file, "");
        tools::BoxConfig box;
        box.calibration = c.device.netft.calibration;
        box.full_scale = c.sensor.range;
        box.faults = faults;
        return std::make_tuple(box, o.box.bind.empty() ? c.device.netft.address : o.box.bind,
                               o.box.port == 0 ? c.device.netft.port : o.box.port);
      },
      [&](runtime::ProcessContext& ctx,
          const std::tuple<tools::BoxConfig, std::string, int>& config) {
        return Run(ctx, o, std::get<0>(config), std::get<1>(config), std::get<2>(config));
      });
}
