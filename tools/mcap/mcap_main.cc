// imp_mcap: inspect and repair MCAP recordings.
//   imp_mcap info FILE...        channels, message counts, time range, metadata (lost samples)
//   imp_mcap recover IN OUT [--compression none|zstd|lz4]
//                                rewrite the intact chunks of a cut or damaged file as a
//                                finalised file (damaged chunks skipped, the summary rebuilt)
// Exit status: 0 on success, 1 on an unreadable or corrupt file, 2 on bad usage (including a
// FILE or IN that is not a regular file of at most 4 GiB).

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "imp/cli/app.h"
#include "imp/cli/checks.h"
#include "imp/error.h"
#include "imp/mcap/mcap.h"
#include "imp/mcap/reader.h"
#include "imp/regular_file.h"

namespace {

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

/// A recording argument: a regular file the reader may hold in memory.
void CheckRecording(const std::string& path) {
  imp::CheckRegularFile(path, imp::mcap::kMaxFileBytes);
}

}  // namespace

int main(int argc, char** argv) {
  auto app = imp::cli::MakeApp("imp_mcap", "Inspects and repairs MCAP recordings.");
  std::vector<std::string> info_files;
  CLI::App* info =
      app->add_subcommand("info", "channels, message counts, time range and metadata of FILEs");
  info->add_option("FILE", info_files, "MCAP recording")
      ->type_name("FILE")
      ->required()
      ->check(imp::cli::ParsedBy(CheckRecording));
  std::string in, out, compression = "zstd";
  CLI::App* recover = app->add_subcommand(
      "recover", "rewrite the intact chunks of a cut or damaged file IN as a finalised file OUT");
  recover->add_option("IN", in, "the cut or damaged recording")
      ->type_name("FILE")
      ->required()
      ->check(imp::cli::ParsedBy(CheckRecording));
  recover->add_option("OUT", out, "the finalised file to write")->type_name("FILE")->required();
  recover->add_option("--compression", compression, "chunk compression: none, zstd or lz4")
      ->type_name("NAME")
      ->capture_default_str()
      ->check(imp::cli::ParsedBy(imp::mcap::ParseCompression));
  if (const int status = imp::cli::Parse(*app, argc, argv); status >= 0) return status;
  // Checked here, not by CLI11's require_subcommand, which would report a missing subcommand
  // before an unknown option.
  if (!info->parsed() && !recover->parsed()) {
    return imp::cli::UsageError("imp_mcap", "a subcommand is required: info or recover");
  }
  try {
    if (info->parsed()) {
      for (const std::string& file : info_files) Info(file);
    } else {
      const imp::mcap::RecoverResult r =
          imp::mcap::Recover(in, out, imp::mcap::ParseCompression(compression));
      std::printf("recovered %zu messages from %zu intact chunks of %s into %s\n", r.messages,
                  r.chunks, in.c_str(), out.c_str());
      for (const std::string& d : r.damage) std::printf("skipped: %s\n", d.c_str());
    }
  } catch (const std::exception& e) {  // imp::Error, and std::bad_alloc on a huge claim alike
    std::fprintf(stderr, "imp_mcap: %s\n", e.what());
    return 1;
  }
  return 0;
}
