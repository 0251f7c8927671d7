#include "runtime/process.h"

#include <algorithm>
#include <cstdio>

#include "imp/error.h"
#include "runtime/cli.h"
#include "runtime/periodic_clock.h"

namespace imp::runtime {
namespace {

constexpr const char* kCommonUsage = R"(common options:
  --config FILE     system configuration (default: deploy/config/paper_experiment.yaml)
  --qos FILE        QoS file (default: qos.yaml beside the configuration)
  --vendor NAME     fastdds or cyclone (default: fastdds)
  --domain N        DDS domain id, 0..230 (default: 0)
  --clock MODE      lockstep or wall (default: lockstep)
  --peer ADDRESS    unicast discovery peer on another host (repeatable); implies not loopback-only
  --interface ADDR  IPv4 address of the one interface all DDS traffic uses (not loopback-only)
  --multicast       with --interface: multicast discovery too (default: unicast peers only)
  --discovery-server IPV4:PORT
                    discover only through this discovery server (repeatable; server ids 0, 1,
                    ... in order), instead of peers or multicast; not every vendor has it
  --profile NAME    plant profile override (ideal, rig or a path)
  --law LAW         control law override (pd, tanhd, hogan)
  --help            this text
)";

std::string DirectoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

// Throws imp::Error with a message naming the offending argument.
ProcessOptions ParseOptions(int argc, char** argv, bool* help, const ExtraOptions& extra) {
  ProcessOptions o;
  *help = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      *help = true;
      return o;
    }
    if (a == "--multicast") {
      o.multicast = true;
      continue;
    }
    if (std::find(extra.flags.begin(), extra.flags.end(), a) != extra.flags.end()) {
      extra.handle(a, "");
      continue;
    }
    if (i + 1 >= argc) throw Error("option '" + a + "' needs a value (or is unknown)");
    const std::string v = argv[++i];
    if (a == "--config") {
      o.config_path = v;
    } else if (a == "--qos") {
      o.qos_path = v;
    } else if (a == "--vendor") {
      try {
        o.vendor = transport::ParseVendor(v);
      } catch (const transport::TransportError&) {
        throw Error("--vendor: unknown vendor '" + v + "' (expected fastdds or cyclone)");
      }
    } else if (a == "--domain") {
      o.domain_id = static_cast<int>(ParseIntOption("--domain", v, 0, 230));
    } else if (a == "--clock") {
      try {
        o.clock = contract::ParseClockMode(v);
      } catch (const Error& e) {
        throw Error(std::string("--clock: ") + e.what());
      }
    } else if (a == "--peer") {
      o.peers.push_back(v);
      o.loopback_only = false;
    } else if (a == "--interface") {
      o.interface_address = v;
      o.loopback_only = false;
    } else if (a == "--discovery-server") {
      o.discovery_servers.push_back(v);
    } else if (a == "--profile") {
      o.profile = v;
    } else if (a == "--law") {
      try {
        ParseLaw(v);
      } catch (const Error& e) {
        throw Error(std::string("--law: ") + e.what());
      }
      o.law = v;
    } else if (!extra.handle || !extra.handle(a, v)) {
      throw Error("unknown option '" + a + "'");
    }
  }
  if (o.multicast && o.interface_address.empty()) throw Error("--multicast needs --interface");
  if (o.multicast && !o.discovery_servers.empty()) {
    throw Error("--multicast and --discovery-server exclude each other");
  }
  if (o.qos_path.empty()) o.qos_path = DirectoryOf(o.config_path) + "/qos.yaml";
  return o;
}

}  // namespace

void Log(const std::string& name, const std::string& message) {
  std::fprintf(stderr, "%s: %s\n", name.c_str(), message.c_str());
  std::fflush(stderr);
}

int RunProcess(int argc, char** argv, const std::string& name, const std::string& usage,
               const std::function<int(ProcessContext&)>& body, const ExtraOptions& extra) {
  StopSignal stop;  // first: DDS threads inherit the blocked signal mask
  ProcessContext ctx;
  ctx.name = name;
  ctx.stop = &stop;
  try {
    bool help = false;
    ctx.options = ParseOptions(argc, argv, &help, extra);
    if (help) {
      std::printf("%s\n%s", usage.c_str(), kCommonUsage);
      return 0;
    }
    if (extra.check) extra.check(ctx.options);
    // The law override is part of the configuration: its design check (eq. 33) runs here too.
    ctx.config = LoadSystemConfig(ctx.options.config_path, ctx.options.profile, ctx.options.law);
    ctx.qos = contract::LoadQosProfile(ctx.options.qos_path, ctx.options.clock, ctx.config.h_s);
  } catch (const Error& e) {
    Log(name, e.what());
    Log(name, "run with --help for usage");
    return 2;
  }
  // Which deadline this process offers/requests on the periodic streams, and from which file:
  // a deployment's QoS settings must be visible where they take effect.
  const auto& deadline = ctx.qos.periodic.deadline;
  Log(name, "QoS " + ctx.options.qos_path + ": periodic deadline " +
                (deadline ? std::to_string(static_cast<double>(deadline->count()) / 1e6) + " ms"
                          : std::string("none")));
  if (ctx.options.clock == contract::ClockMode::kWall && extra.realtime_priority > 0) {
    // Real time where permitted (root or CAP_SYS_NICE): SCHED_FIFO and locked memory, so that
    // page faults and ordinary processes do not stretch the control period.
    const std::string missing = TryRealtime(extra.realtime_priority);
    Log(name, missing.empty() ? "real-time: SCHED_FIFO " + std::to_string(extra.realtime_priority) +
                                    ", memory locked"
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
    pc.name = name;
    pc.socket_receive_buffer_bytes = extra.socket_receive_buffer_bytes;
    ctx.participant = transport::CreateParticipant(pc);
    const int status = body(ctx);
    ctx.participant.reset();
    return status;
  } catch (const transport::TransportError& e) {
    Log(name, std::string("DDS error: ") + e.what());
    return 1;
  } catch (const Error& e) {
    Log(name, e.what());
    return 1;
  }
}

}  // namespace imp::runtime
