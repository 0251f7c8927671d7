// imp_live: the running system in Foxglove Studio or a browser, live (docs/live.md).
//
// Subscribes  every topic of the contract's topic table (or the --allow/--block selection) with
//             the recorder's reader QoS (reliable where the writers are, keep-last 4096, no
//             deadline: compatible with every writer).
// Publishes   nothing on DDS. On TCP --bind:--port (127.0.0.1:8765): a foxglove.websocket.v1
//             server (each topic one channel, encoding cdr, schema omgidl) and, over plain HTTP
//             GET, the page of share/impedance_dds/tools/live/web.
// Never slows the control loop: it stays SCHED_OTHER (the loop runs SCHED_FIFO in wall mode),
// the DDS callbacks only copy into bounded per-client queues and its own thread does the network
// I/O; samples a client's full queue cannot take are dropped, counted, reported to that client
// in a status message and logged at exit.
// Stops on SIGINT/SIGTERM (or after --duration): exit status 0.

#include <chrono>
#include <cstdio>
#include <string>

#include "experiment/system_config.h"
#include "imp/error.h"
#include "live/dds_feed.h"
#include "live/live_server.h"
#include "record/ready_file.h"
#include "record/topic_filter.h"
#include "runtime/cli.h"
#include "runtime/process.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;

constexpr const char* kDescription =
    "imp_live: a Foxglove WebSocket server (foxglove.websocket.v1) and a web page showing the "
    "running system live (docs/live.md).";
constexpr const char* kFooter =
    "Open http://BIND:PORT/ in a browser, or connect Foxglove Studio to ws://BIND:PORT.";

/// What the page needs to draw the arm and the wall, as serverInfo metadata.
std::map<std::string, std::string> Geometry(const SystemConfig& c) {
  const auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  return {{"l1_m", num(c.nominal.l1_m)},
          {"l2_m", num(c.nominal.l2_m)},
          {"wall_point_m", num(c.plant.wall.point_m(0)) + "," + num(c.plant.wall.point_m(1))},
          {"wall_normal", num(c.plant.wall.normal(0)) + "," + num(c.plant.wall.normal(1))},
          {"h_s", num(c.h_s)}};
}

}  // namespace

int main(int argc, char** argv) {
  live::LiveServerOptions server_options;
  server_options.web_dir = cli::DataPath("tools/live/web");
  std::vector<std::string> allow, block;
  std::string ready_file;
  double duration_s = 0;
  std::vector<contract::TopicInfo> topics;
  runtime::ProcessSpec spec("imp_live", "imp_live", kDescription);
  spec.footer = kFooter;
  spec.realtime_priority = 0;  // below everything of the control loop, always
  // It receives every topic on one socket: a large buffer rides out a moment without CPU (as
  // imp_record's).
  spec.socket_receive_buffer_bytes = 4 << 20;
  spec.add_options = [&](CLI::App& app) {
    app.add_option_function<std::string>(
        "--bind",
        [&](const std::string& v) {
          runtime::CheckIpv4Option("--bind", v);
          server_options.bind_address = v;
        },
        "IPv4 address to listen on (default 127.0.0.1: this host only; 0.0.0.0: every "
        "interface)");
    app.add_option("--port", server_options.port, "TCP port (default 8765; 0: any free port)")
        ->check(runtime::IntIn(0, 65535));
    app.add_option("--web-dir", server_options.web_dir,
                   "folder of the page (default: share/impedance_dds/tools/live/web)");
    app.add_option("--max-clients", server_options.max_clients, "connections at once (default 16)")
        ->check(runtime::IntIn(1, 256));
    app.add_option_function<long>(
           "--queue-kib",
           [&](long v) { server_options.max_queue_bytes = static_cast<std::size_t>(v) << 10; },
           "KiB of messages waiting per client before new ones are dropped (default 4096)")
        ->check(runtime::IntIn(16, 1 << 20));
    record::AddTopicOptions(app, allow, block);
    app.add_option("--ready-file", ready_file, "create PATH once the server listens");
    app.add_option_function<double>(
           "--duration", [&](double v) { duration_s = v; },
           "S: stop by itself after S seconds (default: at SIGINT/SIGTERM)")
        ->check(runtime::NumberIn(1e-3, 1e9));
  };
  spec.check = [&](const runtime::ProcessOptions&) { topics = record::SelectTopics(allow, block); };
  const auto load = [](const SystemFile& file, const runtime::ProcessOptions& o) {
    return LoadSystemConfig(file, o.profile, o.law);
  };
  return runtime::RunProcess(
      argc, argv, spec, load, [&](runtime::ProcessContext& ctx, const SystemConfig& config) {
        server_options.metadata = Geometry(config);
        server_options.metadata["vendor"] = std::string(transport::ToString(ctx.options.vendor));
        server_options.metadata["clock"] = contract::ClockModeName(ctx.options.clock);
        server_options.metadata["config"] = ctx.options.config_path;
        live::LiveServer server(live::ChannelsOf(topics), server_options);
        live::DdsFeed feed(*ctx.participant, ctx.qos, topics, server,
                           ctx.options.clock == contract::ClockMode::kLockstep);
        const std::string where = server_options.bind_address + ":" + std::to_string(server.port());
        runtime::Log(ctx.name, "serving " + std::to_string(topics.size()) + " topics on ws://" +
                                   where + " (page: http://" + where + "/)");
        if (!ready_file.empty()) record::WriteReadyFile(ready_file, std::to_string(server.port()));
        const auto start = std::chrono::steady_clock::now();
        while (!ctx.stop->requested()) {
          ctx.stop->WaitFor(100ms);
          if (duration_s > 0 &&
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
                  duration_s) {
            break;
          }
        }
        const live::LiveServerStats s = server.Stats();
        char line[320];
        std::snprintf(line, sizeof line,
                      "received %llu samples (%llu lost on the way); %llu WebSocket clients in "
                      "all, %llu page requests, "
                      "%llu refused; sent %llu messages, dropped %llu (full client queues)",
                      static_cast<unsigned long long>(feed.received()),
                      static_cast<unsigned long long>(feed.lost()),
                      static_cast<unsigned long long>(s.connections),
                      static_cast<unsigned long long>(s.http_requests),
                      static_cast<unsigned long long>(s.rejected),
                      static_cast<unsigned long long>(s.total.sent),
                      static_cast<unsigned long long>(s.total.dropped));
        runtime::Log(ctx.name, line);
        return 0;
      });
}
