// imp_mcap: inspect and repair MCAP recordings.
//   imp_mcap info FILE...              channels, message counts, time range, metadata (lost
//   samples) imp_mcap recover IN OUT [--compression none|zstd|lz4]
//                                      rewrite the valid prefix of a cut file as a finalised file
// Exit status: 0 on success, 1 on an unreadable or corrupt file, 2 on bad usage.

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "imp/error.h"
#include "imp/mcap/reader.h"

namespace {

constexpr const char* kUsage =
    "usage: imp_mcap info FILE...\n"
    "       imp_mcap recover IN OUT [--compression none|zstd|lz4]   (default: zstd)\n";

/// Per-channel tally of one file.
struct Tally {
  std::uint64_t count = 0;
  std::uint64_t bytes = 0;
  std::uint64_t first_ns = 0;
  std::uint64_t last_ns = 0;
};

void Info(const std::string& path) {
  imp::mcap::Reader reader(path);
  std::map<std::uint16_t, Tally> tallies;
  std::uint64_t first = 0;
  std::uint64_t last = 0;
  std::uint64_t total = 0;
  imp::mcap::Message m;
  while (reader.Next(&m)) {
    Tally& t = tallies[m.channel_id];
    if (t.count == 0) t.first_ns = m.log_time_ns;
    t.last_ns = m.log_time_ns;
    ++t.count;
    t.bytes += m.data.size();
    if (total == 0 || m.log_time_ns < first) first = m.log_time_ns;
    if (m.log_time_ns > last) last = m.log_time_ns;
    ++total;
  }
  std::printf("file:      %s\n", path.c_str());
  std::printf("messages:  %llu in %zu chunks\n", static_cast<unsigned long long>(total),
              reader.chunk_count());
  const double span_s = total > 0 ? static_cast<double>(last - first) * 1e-9 : 0.0;
  std::printf("log time:  %.9f .. %.9f s (%.3f s)\n", static_cast<double>(first) * 1e-9,
              static_cast<double>(last) * 1e-9, span_s);
  std::printf("channels:  %zu\n", reader.channels().size());
  for (const auto& [id, channel] : reader.channels()) {
    const Tally& t = tallies[id];
    const auto qos = channel.metadata.find("qos");
    std::printf("  %3u %-26s %-28s %8llu msgs %10llu B  %s\n", id, channel.topic.c_str(),
                channel.schema_name.c_str(), static_cast<unsigned long long>(t.count),
                static_cast<unsigned long long>(t.bytes),
                qos == channel.metadata.end() ? "" : qos->second.c_str());
  }
  for (const auto& [name, values] : reader.metadata()) {
    std::printf("metadata:  %s\n", name.c_str());
    for (const auto& [key, value] : values) {
      std::printf("  %-40s %s\n", key.c_str(), value.c_str());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  try {
    if (args[0] == "info" && args.size() >= 2) {
      for (std::size_t i = 1; i < args.size(); ++i) Info(args[i]);
      return 0;
    }
    if (args[0] == "recover" && (args.size() == 3 || args.size() == 5)) {
      imp::mcap::Compression compression = imp::mcap::Compression::kZstd;
      if (args.size() == 5) {
        if (args[3] != "--compression") {
          std::fprintf(stderr, "imp_mcap: unknown option '%s'\n%s", args[3].c_str(), kUsage);
          return 2;
        }
        compression = imp::mcap::ParseCompression(args[4]);
      }
      const imp::mcap::RecoverResult r = imp::mcap::Recover(args[1], args[2], compression);
      std::printf("recovered %zu messages from %zu complete chunks of %s into %s\n", r.messages,
                  r.chunks, args[1].c_str(), args[2].c_str());
      if (!r.stopped_by.empty()) std::printf("input ended: %s\n", r.stopped_by.c_str());
      return 0;
    }
  } catch (const imp::Error& e) {
    std::fprintf(stderr, "imp_mcap: %s\n", e.what());
    return 1;
  }
  std::fprintf(stderr, "imp_mcap: bad arguments\n%s", kUsage);
  return 2;
}
