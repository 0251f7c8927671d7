#include "report/recorded_runs.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "imp/contract/topics.h"
#include "imp/error.h"
#include "imp/mcap/mcap.h"
#include "imp/mcap/reader.h"
#include "imp/regular_file.h"
#include "imp/transport/cdr.h"
#include "imp/transport/recorded_cdr.h"

namespace imp::tools {
namespace {

namespace fs = std::filesystem;

// Out-of-order delivery (best-effort wall runs) moves a sample back by a few periods at most; a
// drop larger than this is a new run whose processes started counting again.
constexpr std::uint64_t kRestartDrop = 100;

template <class T>
struct Tag {
  using type = T;
};

}  // namespace

std::vector<RecordedRun> ReadRecordedRuns(const std::string& path) {
  mcap::Reader reader(path);
  std::map<std::uint16_t, std::string> topics;
  bool has_states = false;
  for (const auto& [id, channel] : reader.channels()) {
    topics[id] = channel.topic;
    has_states = has_states || channel.topic == contract::kControllerState;
  }
  if (!has_states) {
    throw Error(path + ": no " + std::string(contract::kControllerState) +
                " channel (record that topic to score a run)");
  }
  std::map<std::string, std::string> provenance;
  for (const auto& [name, entries] : reader.metadata()) {
    if (name == "recording") provenance = entries;
  }
  const int schema_version = mcap::RecordingSchemaVersion(reader.metadata());
  provenance["schema_version"] = std::to_string(schema_version);
  const bool wall = provenance.count("clock") != 0 && provenance.at("clock") == "wall";
  struct Span {
    std::uint64_t count = 0, first = 0, last = 0;
  };
  std::map<std::string, Span> spans;
  std::vector<RecordedRun> runs;
  RecordedRun early;  // what comes before the first ControllerState
  const auto current = [&]() -> RecordedRun& { return runs.empty() ? early : runs.back(); };
  std::uint64_t t0_ns = 0;  // the first JointState's stamp
  mcap::Message message;
  while (reader.Next(&message)) {
    const std::string& topic = topics[message.channel_id];
    Span& span = spans[topic];
    if (span.count++ == 0) span.first = message.log_time_ns;
    span.last = message.log_time_ns;
    const auto decode = [&](auto tag) {
      using T = typename decltype(tag)::type;
      try {
        return transport::DeserializeRecordedCdr<T>(message.data.data(), message.data.size(),
                                                    schema_version);
      } catch (const std::exception& e) {
        throw Error(path + ": " + topic + " at log time " + std::to_string(message.log_time_ns) +
                    " ns does not decode: " + e.what());
      }
    };
    if (topic == contract::kJointState) {
      msg::JointState js = decode(Tag<msg::JointState>{});
      if (t0_ns == 0) t0_ns = js.header.stamp_ns;
      current().joints.push_back(std::move(js));
      continue;
    }
    if (topic == contract::kJointCommand && wall) {
      const msg::JointCommand c = decode(Tag<msg::JointCommand>{});
      if (c.answered_stamp_ns != 0 && c.header.stamp_ns >= c.answered_stamp_ns) {
        current().latency_us.push_back(
            static_cast<double>(c.header.stamp_ns - c.answered_stamp_ns) / 1e3);
      }
      continue;
    }
    if (topic == contract::kDiagnostics && wall) {
      const msg::Diagnostics d = decode(Tag<msg::Diagnostics>{});
      if (t0_ns != 0 && d.header.stamp_ns >= t0_ns) {
        current().deadlines.push_back(
            {static_cast<double>(d.header.stamp_ns - t0_ns) / 1e9, d.component, d.deadline_missed});
      }
      continue;
    }
    if (topic != contract::kControllerState) continue;
    msg::ControllerState s = decode(Tag<msg::ControllerState>{});
    if (s.law_name.empty()) {
      throw Error(path + ": ControllerState at log time " + std::to_string(message.log_time_ns) +
                  " ns names no law");
    }
    const std::string& law = s.law_name;
    const bool restart = !runs.empty() && !runs.back().states.empty() &&
                         s.answered_seq + kRestartDrop < runs.back().states.back().answered_seq;
    if (runs.empty() || runs.back().law != law || restart) {
      RecordedRun run;
      run.source = path;
      run.law = law;
      if (runs.empty()) {
        run.joints = std::move(early.joints);
        run.latency_us = std::move(early.latency_us);
        run.deadlines = std::move(early.deadlines);
      }
      runs.push_back(std::move(run));
    }
    runs.back().states.push_back(s);
  }
  if (runs.empty()) throw Error(path + ": the recording holds no ControllerState message");
  std::map<std::string, double> rates;
  for (const auto& [topic, span] : spans) {
    if (span.count > 1 && span.last > span.first) {
      rates[topic] =
          static_cast<double>(span.count - 1) * 1e9 / static_cast<double>(span.last - span.first);
    }
  }
  for (RecordedRun& r : runs) {
    r.provenance = provenance;
    r.rates_hz = rates;
  }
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
