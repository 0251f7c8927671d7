#include "record/recorder.h"

#include <algorithm>
#include <cstdio>

#include "imp/contract/idl_text.h"
#include "imp/contract/messages.h"
#include "imp/contract/qos_profile.h"
#include "imp/error.h"
#include "imp/transport/cdr.h"
#include "runtime/periodic_clock.h"

namespace imp::record {

namespace tp = imp::transport;

contract::TopicQos RecorderQos(const contract::TopicQos& writer_qos, bool best_effort) {
  contract::TopicQos qos;
  qos.reliable = writer_qos.reliable && !best_effort;
  qos.transient_local = writer_qos.transient_local;
  // Keep-last, deep: the callback drains the reader at once, and a keep-last reader never
  // refuses a sample (so never holds back a writer's flow control, as a full keep-all one may).
  qos.history_depth = 4096;
  return qos;  // no deadline, no liveliness lease: compatible with any offer, no QoS events
}

std::string DescribeQos(const contract::TopicQos& qos) {
  std::string s = qos.reliable ? "reliable" : "best_effort";
  s += qos.history_depth == 0 ? ",keep_all" : ",keep_last=" + std::to_string(qos.history_depth);
  s += qos.transient_local ? ",transient_local" : ",volatile";
  char buf[64];
  if (qos.deadline) {
    std::snprintf(buf, sizeof buf, ",deadline=%gs",
                  static_cast<double>(qos.deadline->count()) * 1e-9);
    s += buf;
  }
  if (qos.liveliness_lease) {
    std::snprintf(buf, sizeof buf, ",lease=%gs",
                  static_cast<double>(qos.liveliness_lease->count()) * 1e-9);
    s += buf;
    if (qos.liveliness_kind == contract::LivelinessKind::kManualByTopic) s += ",manual_by_topic";
  }
  return s;
}

/// Writers a reader of a topic with `system_writers` sees when `bridged` of the processes
/// publish through imp_bridge, which has one writer per topic for all of them (at least 1).
int ExpectedWriters(int system_writers, int bridged) {
  if (bridged <= 0) return system_writers;
  return std::max(1, system_writers - bridged + 1);
}

/// A reader of any type, kept alive while recording.
struct Recorder::TopicReader {
  virtual ~TopicReader() = default;
  virtual int MatchedWriters() const = 0;
};

template <class T>
struct Recorder::TypedReader final : Recorder::TopicReader {
  explicit TypedReader(tp::Reader<T> r) : reader(std::move(r)) {}
  int MatchedWriters() const override { return reader.MatchedWriters(); }
  tp::Reader<T> reader;
};

std::uint64_t RunClock::LogTime(msg::MessageType type, std::uint64_t stamp_ns) {
  const bool wall_stamped =
      type == msg::MessageType::kDiagnostics || type == msg::MessageType::kModeCommand;
  if (stamp_ns != 0 && !(lockstep_ && wall_stamped)) {
    newest_ns_ = std::max(newest_ns_, stamp_ns);
    return stamp_ns;
  }
  return newest_ns_;
}

Recorder::Recorder(tp::Participant& participant, const contract::QosProfile& qos,
                   RecorderOptions options)
    : options_(std::move(options)),
      writer_(options_.output, options_.writer),
      run_clock_(options_.lockstep) {
  std::map<msg::MessageType, std::uint16_t> schemas;
  for (const contract::TopicInfo& topic : options_.topics) {
    if (schemas.count(topic.type) == 0) {
      schemas[topic.type] = writer_.AddSchema(std::string(msg::TypeName(topic.type)), "omgidl",
                                              std::string(contract::ImpedanceIdl()));
    }
  }
  for (const contract::TopicInfo& topic : options_.topics) {
    const contract::TopicQos& offered = contract::QosOf(qos, topic.qos_class);
    const contract::TopicQos mine = RecorderQos(offered, options_.best_effort);
    const std::map<std::string, std::string> metadata = {
        {"type", std::string(msg::TypeName(topic.type))},
        {"qos_class", contract::QosClassName(topic.qos_class)},
        {"qos", DescribeQos(offered)},
        {"recorder_qos", DescribeQos(mine)},
    };
    const std::uint16_t channel =
        writer_.AddChannel(schemas.at(topic.type), topic.name, "cdr", metadata);
    TopicStats stats;
    stats.topic = topic.name;
    stats.expected_writers = ExpectedWriters(topic.system_writers, options_.bridged_processes);
    stats_.push_back(stats);
    (void)channel;  // channel ids are 0, 1, ... in this order: stats_[channel]
  }
  if (!options_.info.empty()) writer_.AddMetadata("recording", options_.info);
  // Readers last: from here on callbacks arrive on middleware threads.
  for (std::size_t i = 0; i < options_.topics.size(); ++i) {
    const contract::TopicInfo& topic = options_.topics[i];
    const auto channel = static_cast<std::uint16_t>(i);
    const contract::TopicQos mine =
        RecorderQos(contract::QosOf(qos, topic.qos_class), options_.best_effort);
    msg::VisitMessageType(topic.type, [&](auto tag) {
      using T = typename decltype(tag)::type;
      const msg::MessageType type = topic.type;
      auto reader =
          participant.CreateReader<T>(topic.name, mine, [this, channel, type](const T& v) {
            Sample s{channel,
                     v.header.seq,
                     0,
                     type,
                     v.header.stamp_ns,
                     runtime::RealtimeNs(),
                     v.header.source,
                     tp::SerializeCdr(v)};
            Enqueue(std::move(s));
          });
      readers_.push_back(std::make_unique<TypedReader<T>>(std::move(reader)));
    });
  }
}

Recorder::~Recorder() {
  try {
    Finish();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imp_record: %s\n", e.what());
  }
}

void Recorder::Enqueue(Sample sample) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_bytes_ + sample.data.size() > options_.max_queue_bytes) {
      ++dropped_;
      return;
    }
    queue_bytes_ += sample.data.size();
    sample.log_time_ns = run_clock_.LogTime(sample.type, sample.stamp_ns);
    queue_.push_back(std::move(sample));
  }
  queued_.notify_one();
}

std::size_t Recorder::WriteQueued() {
  std::deque<Sample> batch;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    batch.swap(queue_);
    queue_bytes_ = 0;
  }
  for (const Sample& s : batch) {
    writer_.Write(s.channel, static_cast<std::uint32_t>(s.seq), s.log_time_ns, s.receive_time_ns,
                  s.data.data(), s.data.size());
    TopicStats& stats = stats_[s.channel];
    ++stats.messages;
    stats.bytes += s.data.size();
    stats.loss.Add(s.source, s.seq);
    bytes_ += s.data.size();
  }
  messages_ += batch.size();
  return batch.size();
}

std::size_t Recorder::Pump(std::chrono::nanoseconds timeout) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    queued_.wait_for(lock, timeout, [&] { return !queue_.empty(); });
  }
  return WriteQueued();
}

bool Recorder::AllMatched() const {
  for (std::size_t i = 0; i < readers_.size(); ++i) {
    if (readers_[i]->MatchedWriters() < stats_[i].expected_writers) return false;
  }
  return !readers_.empty();
}

std::vector<TopicStats> Recorder::Stats() const {
  std::vector<TopicStats> out = stats_;
  for (std::size_t i = 0; i < readers_.size() && i < out.size(); ++i) {
    out[i].matched_writers = readers_[i]->MatchedWriters();
  }
  return out;
}

std::uint64_t Recorder::lost() const {
  std::uint64_t total = 0;
  for (const TopicStats& s : stats_) total += s.loss.lost();
  return total;
}

std::uint64_t Recorder::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

void Recorder::Finish() {
  if (finished_) return;
  finished_ = true;
  readers_.clear();  // no callback runs after this
  WriteQueued();
  std::map<std::string, std::string> lost;
  std::uint64_t total = 0;
  for (const TopicStats& s : stats_) {
    lost[s.topic] = std::to_string(s.loss.lost());
    total += s.loss.lost();
    for (const auto& [source, n] : s.loss.lost_by_source()) {
      lost[s.topic + "@" + source] = std::to_string(n);
    }
    if (s.loss.out_of_order() > 0) {
      lost[s.topic + ":out_of_order"] = std::to_string(s.loss.out_of_order());
    }
  }
  lost["total"] = std::to_string(total);
  lost["dropped_by_recorder"] = std::to_string(dropped());
  writer_.AddMetadata("lost_samples", lost);
  writer_.Close();
}

}  // namespace imp::record
