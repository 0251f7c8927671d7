#include "record/recording_gaps.h"

#include <map>
#include <set>
#include <utility>

#include "imp/error.h"
#include "imp/mcap/reader.h"
#include "imp/transport/cdr.h"
#include "imp/transport/visit.h"
#include "wire/topic_table.h"

namespace imp::record {
namespace {

namespace tp = imp::transport;

// The topics judged for gaps, with their message type.
std::map<std::string, tp::MessageType> JudgedTopics() {
  std::map<std::string, tp::MessageType> topics;
  for (const wire::TopicInfo& t : wire::AllTopics()) {
    if (t.qos_class == wire::QosClass::kPeriodic || t.qos_class == wire::QosClass::kState) {
      topics.emplace(t.name, t.type);
    }
  }
  return topics;
}

}  // namespace

std::vector<StreamGaps> RecordingGapsBefore(const std::string& path, std::uint64_t before_log_ns) {
  mcap::Reader reader(path);
  const std::map<std::string, tp::MessageType> judged = JudgedTopics();
  std::map<std::uint16_t, std::pair<std::string, tp::MessageType>> channels;
  for (const auto& [id, channel] : reader.channels()) {
    const auto t = judged.find(channel.topic);
    if (t != judged.end()) channels.emplace(id, *t);
  }
  std::map<std::pair<std::string, std::string>, std::set<std::uint64_t>> seen;
  mcap::Message m;
  while (reader.Next(&m)) {
    if (m.log_time_ns >= before_log_ns) continue;
    const auto c = channels.find(m.channel_id);
    if (c == channels.end()) continue;
    const auto& [topic, type] = c->second;
    tp::Header header;
    try {
      header = tp::VisitMessageType(type, [&](auto tag) {
        using T = typename decltype(tag)::type;
        return tp::DeserializeCdr<T>(m.data.data(), m.data.size()).header;
      });
    } catch (const std::exception& e) {
      throw Error(path + ": " + topic + " message at log time " + std::to_string(m.log_time_ns) +
                  " ns does not decode: " + e.what());
    }
    seen[{topic, header.source}].insert(header.seq);
  }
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

}  // namespace imp::record
