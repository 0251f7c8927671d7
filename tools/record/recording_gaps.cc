#include "record/recording_gaps.h"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "imp/contract/messages.h"
#include "imp/contract/topic_table.h"
#include "imp/contract/topics.h"
#include "imp/error.h"
#include "imp/mcap/reader.h"
#include "imp/transport/cdr.h"
#include "imp/transport/recorded_cdr.h"

namespace imp::record {
namespace {

namespace tp = imp::transport;

std::optional<msg::MessageType> TypeOf(const std::string& topic) {
  for (const contract::TopicInfo& t : contract::AllTopics()) {
    if (topic == t.name) return t.type;
  }
  return std::nullopt;
}

// Calls `f(topic, header, receive_ns)` for every message of `topics` in the file, with the
// time imp_record received it (system clock): the publish time from schema version 2 on, the
// log time before (docs/recording.md, "Schema versions").
void ForEachHeader(
    const std::string& path, const std::vector<std::string>& topics,
    const std::function<void(const std::string&, const msg::Header&, std::uint64_t)>& f) {
  mcap::Reader reader(path);
  const int version = mcap::RecordingSchemaVersion(reader.metadata());
  std::map<std::uint16_t, std::pair<std::string, msg::MessageType>> channels;
  for (const auto& [id, channel] : reader.channels()) {
    const auto type = TypeOf(channel.topic);
    if (type && std::find(topics.begin(), topics.end(), channel.topic) != topics.end()) {
      channels.emplace(id, std::make_pair(channel.topic, *type));
    }
  }
  mcap::Message m;
  while (reader.Next(&m)) {
    const auto c = channels.find(m.channel_id);
    if (c == channels.end()) continue;
    const auto& [topic, type] = c->second;
    msg::Header header;
    try {
      header = msg::VisitMessageType(type, [&](auto tag) {
        using T = typename decltype(tag)::type;
        return tp::DeserializeRecordedCdr<T>(m.data.data(), m.data.size(), version).header;
      });
    } catch (const std::exception& e) {
      throw Error(path + ": " + topic + " message at log time " + std::to_string(m.log_time_ns) +
                  " ns does not decode: " + e.what());
    }
    f(topic, header, version >= 2 ? m.publish_time_ns : m.log_time_ns);
  }
}

}  // namespace

const std::vector<std::string>& CountedStreams() {
  static const std::vector<std::string> topics = {contract::kJointState, contract::kWrench,
                                                  contract::kPlantJoints, contract::kPlantWrench,
                                                  contract::kPlantTruth};
  return topics;
}

std::vector<StreamGaps> RecordingGapsBefore(const std::string& path, std::uint64_t before_log_ns) {
  std::map<std::pair<std::string, std::string>, std::set<std::uint64_t>> seen;
  ForEachHeader(path, CountedStreams(),
                [&](const std::string& topic, const msg::Header& h, std::uint64_t log_ns) {
                  if (log_ns < before_log_ns) seen[{topic, h.source}].insert(h.seq);
                });
  std::vector<StreamGaps> out;
  for (const auto& [key, seqs] : seen) {
    StreamGaps g;
    g.topic = key.first;
    g.source = key.second;
    g.messages = seqs.size();
    g.first_seq = *seqs.begin();
    g.last_seq = *seqs.rbegin();
    g.missing = g.last_seq - g.first_seq + 1 - g.messages;
    out.push_back(g);
  }
  return out;
}

std::map<std::string, std::uint64_t> MessagesPerTopic(const std::string& path) {
  mcap::Reader reader(path);
  std::map<std::string, std::uint64_t> count;
  mcap::Message m;
  while (reader.Next(&m)) {
    const auto c = reader.channels().find(m.channel_id);
    if (c != reader.channels().end()) ++count[c->second.topic];
  }
  return count;
}

std::uint64_t MissingFromRecording(const std::string& path, const std::string& topic,
                                   const std::string& source,
                                   const std::vector<std::uint64_t>& seqs) {
  std::set<std::uint64_t> recorded;
  ForEachHeader(path, {topic}, [&](const std::string&, const msg::Header& h, std::uint64_t) {
    if (h.source == source) recorded.insert(h.seq);
  });
  return static_cast<std::uint64_t>(std::count_if(
      seqs.begin(), seqs.end(), [&](std::uint64_t s) { return recorded.count(s) == 0; }));
}

}  // namespace imp::record
