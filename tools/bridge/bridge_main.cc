// imp_bridge: joins two DDS participants by forwarding every topic of the system between them
// (docs/deploy.md, "Mixed vendors with the discovery server").
//
// Side A is the process's common options (--vendor, --domain, --interface, --discovery-server);
// side B is a participant of --b-vendor on --b-domain that discovers --b-peer by unicast, on the
// same interface. Subscribes and publishes every topic of
// components/contract/include/imp/contract/topics.h on both sides. With --security DIR both
// sides hold that one identity (imp_deploy keys: `bridge`, which may read and write every topic),
// so each side's vendor talks securely to its own side (docs/security.md). Prints "ready" on
// stdout once every entity exists. Stops on SIGINT/SIGTERM with exit status 0.

#include <chrono>
#include <cstdio>
#include <optional>
#include <set>
#include <string>

#include "bridge/vendor_bridge.h"
#include "imp/error.h"
#include "record/topic_filter.h"
#include "runtime/cli.h"
#include "runtime/process.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;
namespace tp = imp::transport;

constexpr const char* kDescription =
    "imp_bridge: forwards every topic of the system between two DDS participants.";
constexpr const char* kFooter =
    "Side A is the participant the common options describe. Prints \"ready\" on stdout once both\n"
    "sides' writers and readers exist, a line a second on stderr, and per topic at exit the\n"
    "samples forwarded each way.";

tp::Vendor VendorNamed(const std::string& option, const std::string& name) {
  try {
    return tp::ParseVendor(name);
  } catch (const tp::TransportError&) {
    throw Error(option + ": unknown vendor '" + name + "' (expected fastdds or cyclone)");
  }
}

}  // namespace

int main(int argc, char** argv) {
  bridge::BridgeOptions options;
  options.contract_directions = true;  // each topic only the ways its publishers can send it
  std::optional<tp::Vendor> b_vendor;
  std::optional<int> b_domain;
  std::vector<std::string> b_peers;
  runtime::ProcessSpec spec("imp_bridge", "imp_bridge", kDescription);
  spec.footer = kFooter;
  // In the control path: the components' real-time priority (the default).
  spec.socket_receive_buffer_bytes = 4 << 20;  // every topic on one socket, as the recorder
  spec.add_options = [&](CLI::App& app) {
    runtime::AddRepeatable(
        app, "--b-sources",
        [&](const std::string& v) {
          for (const std::string& s : record::SplitPatterns(v, "--b-sources")) {
            options.b_sources.insert(s);
          }
        },
        "LIST: header.source of every writer on side B, comma-separated (e.g. "
        "plant,force_sensor): what B sends to A; everything else goes A to B");
    app.add_option_function<std::string>(
        "--b-vendor", [&](const std::string& v) { b_vendor = VendorNamed("--b-vendor", v); },
        "side B's vendor (default: the other one of --vendor)");
    app.add_option_function<int>(
           "--b-domain", [&](int v) { b_domain = v; }, "side B's DDS domain (default: --domain)")
        ->check(runtime::IntIn(0, 230));
    runtime::AddRepeatable(
        app, "--b-peer", [&](const std::string& v) { b_peers.push_back(v); },
        "side B's unicast discovery peer (repeatable); side B never uses a discovery server or "
        "multicast");
  };
  tp::ParticipantConfig b;
  spec.check = [&](const runtime::ProcessOptions& a) {
    if (options.b_sources.empty()) throw Error("--b-sources LIST is required");
    b.vendor = b_vendor.value_or(a.vendor == tp::Vendor::kFastDds ? tp::Vendor::kCyclone
                                                                  : tp::Vendor::kFastDds);
    b.domain_id = b_domain.value_or(a.domain_id);
    if (b.vendor == a.vendor && b.domain_id == a.domain_id) {
      throw Error("side B is side A (same vendor and domain): give --b-vendor or --b-domain");
    }
  };
  return runtime::RunProcess(argc, argv, spec, [&](runtime::ProcessContext& ctx) -> int {
    b.loopback_only = ctx.options.loopback_only && b_peers.empty();
    b.interface_address = ctx.options.interface_address;
    b.unicast_peers = b_peers;
    b.name = "imp_bridge_b";
    b.socket_receive_buffer_bytes = spec.socket_receive_buffer_bytes;
    b.security_folder = ctx.options.security_folder;  // checked before side A was created
    const auto side_b = tp::CreateParticipant(b);
    std::string sources;
    for (const std::string& s : options.b_sources) sources += (sources.empty() ? "" : ",") + s;
    bridge::VendorBridge bridge(*ctx.participant, *side_b, ctx.qos, options);
    runtime::Log(ctx.name, "forwarding " + std::to_string(options.topics.size()) + " topics: A " +
                               std::string(tp::ToString(ctx.options.vendor)) + " domain " +
                               std::to_string(ctx.options.domain_id) + " <-> B " +
                               std::string(tp::ToString(b.vendor)) + " domain " +
                               std::to_string(b.domain_id) + " (B sources " + sources + ")");
    std::printf("ready\n");
    std::fflush(stdout);
    auto total = [&bridge] {
      std::uint64_t n = 0;
      for (const auto& s : bridge.Stats()) n += s.a_to_b + s.b_to_a;
      return n;
    };
    std::uint64_t last = 0;
    while (!ctx.stop->WaitFor(1s)) {
      const std::uint64_t now = total();
      if (now != last) runtime::Log(ctx.name, std::to_string(now) + " samples forwarded");
      last = now;
    }
    char line[256];  // through the log, after its last progress line
    std::snprintf(line, sizeof line, "%-26s %10s %10s %8s", "topic", "A->B", "B->A", "refused");
    runtime::Log(ctx.name, line);
    for (const bridge::BridgeTopicStats& s : bridge.Stats()) {
      std::snprintf(line, sizeof line, "%-26s %10llu %10llu %8llu", s.topic.c_str(),
                    static_cast<unsigned long long>(s.a_to_b),
                    static_cast<unsigned long long>(s.b_to_a),
                    static_cast<unsigned long long>(s.write_errors));
      runtime::Log(ctx.name, line);
    }
    return 0;
  });
}
