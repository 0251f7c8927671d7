// imp_record: records the system's DDS topics into an MCAP file (docs/recording.md).
//
// Subscribes  every topic of components/contract/include/imp/contract/topics.h (or the
// --allow/--block selection), with
//             the QoS class of qos.yaml that its writers use (see RecorderQos).
// Publishes   nothing.
// Stops on SIGINT/SIGTERM (or after --duration): the file is finalised and the exit status is 0.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "imp/cli/version.h"
#include "imp/contract/idl_text.h"
#include "imp/error.h"
#include "imp/mcap/mcap.h"
#include "record/file_digest.h"
#include "record/ready_file.h"
#include "record/recorder.h"
#include "record/topic_filter.h"
#include "runtime/cli.h"
#include "runtime/process.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;

constexpr const char* kDescription =
    "imp_record: records the system's DDS topics into an MCAP file (docs/recording.md).";
constexpr const char* kFooter =
    "Prints progress on stderr once a second and, at exit, the messages and lost samples per "
    "topic.";

/// Parses a positive number of seconds; throws imp::Error naming `option`.
double ParseSeconds(const std::string& option, const std::string& v) {
  char* end = nullptr;
  const double s = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !(s > 0)) {
    throw Error(option + ": expected a positive number of seconds, got '" + v + "'");
  }
  return s;
}

/// Parses BYTES with an optional k/M/G suffix; throws imp::Error naming `option`.
std::uint64_t ParseBytes(const std::string& option, const std::string& v) {
  char* end = nullptr;
  const double n = std::strtod(v.c_str(), &end);
  double scale = 1;
  if (end != v.c_str() && *end != '\0' && end[1] == '\0') {
    scale = *end == 'k' ? 1e3 : *end == 'M' ? 1e6 : *end == 'G' ? 1e9 : 0;
    if (scale > 0) ++end;
  }
  if (end == v.c_str() || *end != '\0' || !(n * scale >= 1)) {
    throw Error(option + ": expected a positive byte count (suffix k, M or G), got '" + v + "'");
  }
  return static_cast<std::uint64_t>(n * scale);
}

std::string Mib(std::uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f MiB", static_cast<double>(bytes) / (1 << 20));
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  record::RecorderOptions options;
  options.writer.compression = mcap::Compression::kZstd;
  std::vector<std::string> allow, block;
  std::string ready_file;
  std::vector<std::string> extra_info;
  double duration_s = 0;
  runtime::ProcessSpec spec("imp_record", "imp_record", kDescription);
  spec.footer = kFooter;
  // Wall clock: SCHED_FIFO 10, below the control loop's 50 (which always preempts it) but above
  // ordinary load, which would otherwise starve the best-effort readers into losing samples.
  spec.realtime_priority = 10;
  // It receives every topic on one socket: a large buffer rides out a moment without CPU.
  spec.socket_receive_buffer_bytes = 4 << 20;
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--output", options.output,
                   "MCAP file to write (with splitting: FILE_000.mcap, FILE_001.mcap, ...)");
    record::AddTopicOptions(app, allow, block);
    app.add_option_function<std::string>(
        "--compression",
        [&](const std::string& v) { options.writer.compression = mcap::ParseCompression(v); },
        "none, zstd or lz4 chunk compression (default: zstd)");
    app.add_option_function<std::string>(
        "--chunk-size",
        [&](const std::string& v) { options.writer.chunk_size = ParseBytes("--chunk-size", v); },
        "BYTES: uncompressed bytes per chunk (default: 262144)");
    app.add_option_function<std::string>(
        "--split-size",
        [&](const std::string& v) {
          options.writer.split_size_bytes = ParseBytes("--split-size", v);
        },
        "BYTES: start a new file beyond this size (suffix k, M or G; default: never)");
    app.add_option_function<std::string>(
        "--split-duration",
        [&](const std::string& v) {
          options.writer.split_duration_ns =
              static_cast<std::uint64_t>(ParseSeconds("--split-duration", v) * 1e9);
        },
        "S: start a new file after S seconds of recording (default: never)");
    app.add_flag("--best-effort", options.best_effort,
                 "best-effort readers even where the writers are reliable");
    app.add_option("--info", extra_info,
                   "KEY=VALUE: one more entry of the \"recording\" metadata (imp_run gives "
                   "vendors, profile; repeatable)")
        ->type_name("KEY=VALUE");
    app.add_option("--ready-file", ready_file,
                   "create PATH once every topic has matched the system's writers");
    app.add_option_function<std::string>(
        "--duration", [&](const std::string& v) { duration_s = ParseSeconds("--duration", v); },
        "S: stop by itself after S seconds (default: at SIGINT/SIGTERM)");
    app.add_option("--bridged", options.bridged_processes,
                   "N of the system's processes publish through imp_bridge (its one writer per "
                   "topic stands for them in the ready check; default 0)")
        ->check(runtime::IntIn(0, 5));
  };
  spec.check = [&](const runtime::ProcessOptions&) {
    if (options.output.empty()) throw Error("--output FILE is required");
    // Before the system starts (imp_run starts the recorder with it): a folder that cannot take
    // the file is a usage error, not a failure halfway through a run.
    const auto slash = options.output.find_last_of('/');
    const std::string folder = slash == std::string::npos ? "."
                               : slash == 0               ? "/"
                                                          : options.output.substr(0, slash);
    if (::access(folder.c_str(), W_OK | X_OK) != 0) {
      throw Error("--output " + options.output + ": folder " + folder +
                  " does not exist or is not writable");
    }
    options.topics = record::SelectTopics(allow, block);
    for (const std::string& item : extra_info) {
      const auto eq = item.find('=');
      if (eq == std::string::npos || eq == 0) {
        throw Error("--info: expected KEY=VALUE, got '" + item + "'");
      }
    }
  };
  return runtime::RunProcess(argc, argv, spec, [&](runtime::ProcessContext& ctx) -> int {
    options.writer.profile = "";
    options.info = {{"vendor", std::string(transport::ToString(ctx.options.vendor))},
                    {"domain", std::to_string(ctx.options.domain_id)},
                    {"clock", contract::ClockModeName(ctx.options.clock)},
                    {"config", ctx.options.config_path},
                    {"qos_file", ctx.options.qos_path},
                    {"compression", std::string(mcap::ToString(options.writer.compression))},
                    {"best_effort", options.best_effort ? "true" : "false"}};
    if (!ctx.options.law.empty()) options.info["law"] = ctx.options.law;  // the law recorded
    // How the run was made (imp_report's provenance; docs/recording.md).
    char h[32];
    std::snprintf(h, sizeof h, "%.9g", ctx.timing.h_s);
    options.info["schema_version"] = std::to_string(contract::kSchemaVersion);
    options.info["date_utc"] = record::UtcNow();
    options.info["commit"] = GitCommit();
    options.info["version"] = ProjectVersion();
    options.info["config_sha256"] = record::Sha256OfFile(ctx.options.config_path);
    options.info["h_s"] = h;
    for (const std::string& item : extra_info) {
      options.info[item.substr(0, item.find('='))] = item.substr(item.find('=') + 1);
    }
    options.lockstep = ctx.options.clock == contract::ClockMode::kLockstep;
    record::Recorder recorder(*ctx.participant, ctx.qos, options);
    runtime::Log(ctx.name, "recording " + std::to_string(options.topics.size()) + " topics to " +
                               options.output);
    const auto start = std::chrono::steady_clock::now();
    auto last_report = start;
    std::uint64_t last_messages = 0;
    bool ready = false;
    while (!ctx.stop->requested()) {
      recorder.Pump(100ms);
      const auto now = std::chrono::steady_clock::now();
      if (!ready && recorder.AllMatched()) {
        ready = true;
        runtime::Log(ctx.name, "ready: every topic has matched the system's writers");
        if (!ready_file.empty()) record::WriteReadyFile(ready_file, "ready");
      }
      if (now - last_report >= 1s) {
        const double dt = std::chrono::duration<double>(now - last_report).count();
        int matched = 0;
        for (const auto& s : recorder.Stats()) matched += s.matched_writers > 0 ? 1 : 0;
        char line[256];
        std::snprintf(
            line, sizeof line, "%zu topics (%d with writers), %llu msgs, %s, %.0f msg/s, %llu lost",
            options.topics.size(), matched, static_cast<unsigned long long>(recorder.messages()),
            Mib(recorder.bytes()).c_str(),
            static_cast<double>(recorder.messages() - last_messages) / dt,
            static_cast<unsigned long long>(recorder.lost()));
        runtime::Log(ctx.name, line);
        last_report = now;
        last_messages = recorder.messages();
      }
      if (duration_s > 0 && std::chrono::duration<double>(now - start).count() >= duration_s) {
        break;
      }
    }
    recorder.Finish();
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Through the log, after its last progress line.
    char line[512];
    std::snprintf(line, sizeof line, "%-26s %10s %8s %s", "topic", "messages", "lost",
                  "lost per source");
    runtime::Log(ctx.name, line);
    for (const record::TopicStats& s : recorder.Stats()) {
      std::string by_source;
      for (const auto& [source, n] : s.loss.lost_by_source()) {
        if (n > 0) by_source += source + "=" + std::to_string(n) + " ";
      }
      std::snprintf(line, sizeof line, "%-26s %10llu %8llu %s", s.topic.c_str(),
                    static_cast<unsigned long long>(s.messages),
                    static_cast<unsigned long long>(s.loss.lost()), by_source.c_str());
      runtime::Log(ctx.name, line);
    }
    std::snprintf(line, sizeof line,
                  "total %llu messages, %s in %.1f s, lost %llu, dropped by the recorder "
                  "%llu; wrote",
                  static_cast<unsigned long long>(recorder.messages()),
                  Mib(recorder.bytes()).c_str(), elapsed,
                  static_cast<unsigned long long>(recorder.lost()),
                  static_cast<unsigned long long>(recorder.dropped()));
    std::string total = line;
    for (const std::string& p : recorder.paths()) total += " " + p;
    runtime::Log(ctx.name, total);
    return 0;
  });
}
