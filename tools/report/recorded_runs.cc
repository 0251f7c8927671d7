#include "report/recorded_runs.h"

#include <algorithm>
#include <filesystem>

#include "imp/contract/topics.h"
#include "imp/error.h"
#include "imp/mcap/reader.h"
#include "imp/regular_file.h"
#include "imp/transport/cdr.h"

namespace imp::tools {
namespace {

namespace fs = std::filesystem;

// Out-of-order delivery (best-effort wall runs) moves a sample back by a few periods at most; a
// drop larger than this is a new run whose processes started counting again.
constexpr std::uint64_t kRestartDrop = 100;

}  // namespace

std::vector<RecordedRun> ReadRecordedRuns(const std::string& path) {
  mcap::Reader reader(path);
  std::vector<std::uint16_t> state_channels;
  for (const auto& [id, channel] : reader.channels()) {
    if (channel.topic == contract::kControllerState) state_channels.push_back(id);
  }
  if (state_channels.empty()) {
    throw Error(path + ": no " + std::string(contract::kControllerState) +
                " channel (record that topic to score a run)");
  }
  std::vector<RecordedRun> runs;
  mcap::Message message;
  while (reader.Next(&message)) {
    if (std::find(state_channels.begin(), state_channels.end(), message.channel_id) ==
        state_channels.end()) {
      continue;
    }
    msg::ControllerState s;
    try {
      s = transport::DeserializeCdr<msg::ControllerState>(message.data.data(), message.data.size());
    } catch (const std::exception& e) {
      throw Error(path + ": ControllerState at log time " + std::to_string(message.log_time_ns) +
                  " ns does not decode: " + e.what());
    }
    if (s.law.empty()) {
      throw Error(path + ": ControllerState at log time " + std::to_string(message.log_time_ns) +
                  " ns names no law");
    }
    const std::string& law = s.law;
    const bool restart = !runs.empty() && !runs.back().states.empty() &&
                         s.answered_seq + kRestartDrop < runs.back().states.back().answered_seq;
    if (runs.empty() || runs.back().law != law || restart) runs.push_back({path, law, {}});
    runs.back().states.push_back(s);
  }
  if (runs.empty()) throw Error(path + ": the recording holds no ControllerState message");
  return runs;
}

std::vector<std::string> ExpandRecordings(const std::vector<std::string>& arguments) {
  std::vector<std::string> files;
  for (const std::string& a : arguments) {
    std::error_code ec;
    if (fs::is_directory(a, ec)) {
      std::vector<std::string> found;
      for (const auto& entry : fs::directory_iterator(a)) {
        if (entry.is_regular_file() && entry.path().extension() == ".mcap") {
          found.push_back(entry.path().string());
        }
      }
      if (found.empty()) throw Error(a + ": directory holds no .mcap recording");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(a, ec)) {
      CheckRegularFile(a, mcap::kMaxFileBytes);  // a FIFO, a device or a huge file: refused
      files.push_back(a);
    } else {
      throw Error(a + ": no such recording");
    }
  }
  if (files.empty()) throw Error("no recording given");
  return files;
}

}  // namespace imp::tools
