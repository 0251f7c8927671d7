#include "runtime/process.h"

#include "imp/cli/app.h"
#include "imp/cli/checks.h"
#include "imp/error.h"
#include "imp/impedance_law.h"
#include "imp/potential_registry.h"
#include "imp/transport/security.h"
#include "runtime/cli.h"
#include "runtime/periodic_clock.h"
#include "runtime/realtime.h"

namespace imp::runtime {
namespace {

std::string DirectoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

transport::Vendor VendorNamed(const std::string& name) {
  try {
    return transport::ParseVendor(name);
  } catch (const transport::TransportError&) {
    throw Error("unknown vendor '" + name + "' (expected fastdds or cyclone)");
  }
}

// The common options of every process, bound to `o`.
void AddCommonOptions(CLI::App& app, ProcessOptions& o) {
  app.add_option("--config", o.config_path,
                 "system configuration (default: deploy/config/paper_experiment.yaml)");
  app.add_option("--qos", o.qos_path, "QoS file (default: qos.yaml beside the configuration)");
  app.add_option_function<std::string>(
         "--vendor", [&o](const std::string& v) { o.vendor = VendorNamed(v); },
         "fastdds or cyclone (default: fastdds)")
      ->check(cli::ParsedBy([](const std::string& v) { VendorNamed(v); }, "NAME"));
  app.add_option("--domain", o.domain_id, "DDS domain id (default: 0)")->check(IntIn(0, 230));
  app.add_option_function<std::string>(
         "--clock", [&o](const std::string& v) { o.clock = contract::ParseClockMode(v); },
         "lockstep or wall (default: lockstep)")
      ->check(cli::ParsedBy([](const std::string& v) { contract::ParseClockMode(v); }, "MODE"));
  AddRepeatable(
      app, "--peer", [&o](const std::string& v) { o.peers.push_back(v); },
      "unicast discovery peer on another host (repeatable); implies not loopback-only");
  app.add_option("--interface", o.interface_address,
                 "IPv4 address of the one interface all DDS traffic uses (not loopback-only)");
  app.add_flag("--multicast", o.multicast,
               "with --interface: multicast discovery too (default: unicast peers only)");
  AddRepeatable(
      app, "--discovery-server", [&o](const std::string& v) { o.discovery_servers.push_back(v); },
      "IPV4:PORT: discover only through this discovery server (repeatable; server ids 0, 1, ... "
      "in order), instead of peers or multicast; not every vendor has it");
  app.add_option("--security", o.security_folder,
                 "DDS Security with the identity in DIR (made by imp_deploy keys; default: none)")
      ->type_name("DIR");
  app.add_option("--miss-timeline", o.miss_timeline,
                 "write when each deadline miss was noticed (CLOCK_MONOTONIC ns) to FILE at exit, "
                 "for imp_run's attribution to host pauses (docs/qos.md)")
      ->type_name("FILE");
  app.add_option("--observers", o.observers,
                 "N readers beyond the system's own (a recorder) that every writer of the run's "
                 "streams must match before this process is ready (default: 0)")
      ->check(IntIn(0, 8));
  app.add_option("--profile", o.profile, "plant profile override (ideal, rig or a path)");
  app.add_option("--law", o.law, "control law override (" + LawNameList() + ")")
      ->check(cli::ParsedBy([](const std::string& v) { ParseLaw(v); }, "LAW"));
}

// Cross-option rules of the common options; throws imp::Error.
void CheckCommonOptions(ProcessOptions& o) {
  if (o.multicast && o.interface_address.empty()) throw Error("--multicast needs --interface");
  if (o.multicast && !o.discovery_servers.empty()) {
    throw Error("--multicast and --discovery-server exclude each other");
  }
  if (!o.interface_address.empty()) CheckIpv4Option("--interface", o.interface_address);
  for (const std::string& peer : o.peers) CheckIpv4Option("--peer", peer);
  o.loopback_only = o.peers.empty() && o.interface_address.empty();
  if (o.qos_path.empty()) o.qos_path = DirectoryOf(o.config_path) + "/qos.yaml";
}

}  // namespace

int RunProcess(int argc, char** argv, const ProcessSpec& spec,
               const std::function<int(ProcessContext&)>& body) {
  StopSignal stop;  // first: DDS threads inherit the blocked signal mask
  ProcessContext ctx;
  ctx.name = spec.name;
  ctx.stop = &stop;
  const std::unique_ptr<CLI::App> app = cli::MakeApp(spec.binary, spec.description);
  // A repeated option takes its last value, as a later word overrides an earlier one.
  app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  AddCommonOptions(*app, ctx.options);
  if (spec.add_options) spec.add_options(*app);
  if (!spec.footer.empty()) app->footer(spec.footer);
  try {
    const int parsed = cli::Parse(*app, argc, argv);  // option callbacks may throw imp::Error
    if (parsed >= 0) return parsed;
    CheckCommonOptions(ctx.options);
    if (spec.check) spec.check(ctx.options);
  } catch (const Error& e) {
    return cli::UsageError(spec.binary, e.what());
  }
  try {
    const SystemFile file = SystemFile::Load(ctx.options.config_path);
    ctx.timing = file.timing();
    if (spec.load_config) spec.load_config(file, ctx.options);  // before the QoS file, as ever
    ctx.qos = contract::LoadQosProfile(ctx.options.qos_path, ctx.options.clock, ctx.timing.h_s);
    if (!ctx.options.security_folder.empty()) {  // a bad identity is a configuration error
      transport::CheckSecurityFiles(transport::SecurityFilesIn(ctx.options.security_folder));
    }
  } catch (const std::exception& e) {  // imp::Error, and anything a library throws alike
    Log(ctx.name, e.what());
    return cli::kExitUsage;
  }
  // Which deadline this process offers/requests on the periodic streams, and from which file:
  // a deployment's QoS settings must be visible where they take effect.
  const auto& deadline = ctx.qos.periodic.deadline;
  Log(ctx.name, "QoS " + ctx.options.qos_path + ": periodic deadline " +
                    (deadline ? std::to_string(static_cast<double>(deadline->count()) / 1e6) + " ms"
                              : std::string("none")));
  // Real time where permitted (root or CAP_SYS_NICE): SCHED_FIFO and locked memory, so that
  // page faults and ordinary processes do not stretch the control period. Entered before the
  // participant exists, not once the peers matched: later spared a loop already running on the
  // host its misses, but a restarted controller then took 0.5-1.9 s longer to discover its peers
  // (6 of 7 restarts, against 0 of 6; docs/qos.md, "Starting beside a running loop").
  if (ctx.options.clock == contract::ClockMode::kWall && spec.realtime_priority > 0) {
    const std::string missing = MakeProcessRealtime(spec.realtime_priority);
    Log(ctx.name, missing.empty() ? "real-time: SCHED_FIFO " +
                                        std::to_string(spec.realtime_priority) + ", memory locked"
                                  : "real-time: " + missing);
  }
  try {
    transport::ParticipantConfig pc;
    pc.vendor = ctx.options.vendor;
    pc.domain_id = ctx.options.domain_id;
    pc.loopback_only = ctx.options.loopback_only;
    pc.unicast_peers = ctx.options.peers;
    pc.interface_address = ctx.options.interface_address;
    pc.allow_multicast = ctx.options.multicast;
    pc.discovery_servers = ctx.options.discovery_servers;
    pc.name = ctx.name;
    pc.socket_receive_buffer_bytes = spec.socket_receive_buffer_bytes;
    pc.security_folder = ctx.options.security_folder;
    ctx.participant = transport::CreateParticipant(pc);
    const int status = body(ctx);
    ctx.participant.reset();
    return status;
  } catch (const transport::TransportError& e) {
    Log(ctx.name, std::string("DDS error: ") + e.what());
    return cli::kExitFailure;
  } catch (const std::exception& e) {  // imp::Error, and anything a library throws alike
    Log(ctx.name, e.what());
    return cli::kExitFailure;
  }
}

}  // namespace imp::runtime
