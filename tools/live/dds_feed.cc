#include "live/dds_feed.h"

#include "imp/contract/idl_text.h"
#include "imp/contract/messages.h"
#include "imp/transport/cdr.h"
#include "record/recorder.h"

namespace imp::live {

namespace tp = imp::transport;

std::vector<Channel> ChannelsOf(const std::vector<contract::TopicInfo>& topics) {
  std::vector<Channel> channels;
  for (std::size_t i = 0; i < topics.size(); ++i) {
    channels.push_back({static_cast<std::uint32_t>(i + 1), topics[i].name,
                        std::string(msg::TypeName(topics[i].type)),
                        std::string(contract::ImpedanceIdl())});
  }
  return channels;
}

struct DdsFeed::TopicReader {
  virtual ~TopicReader() = default;
};

template <class T>
struct DdsFeed::TypedReader final : DdsFeed::TopicReader {
  explicit TypedReader(tp::Reader<T> r) : reader(std::move(r)) {}
  tp::Reader<T> reader;
};

DdsFeed::DdsFeed(tp::Participant& participant, const contract::QosProfile& qos,
                 const std::vector<contract::TopicInfo>& topics, LiveServer& server, bool lockstep)
    : loss_(topics.size()), run_clock_(lockstep) {
  for (std::size_t i = 0; i < topics.size(); ++i) {
    const contract::TopicInfo& topic = topics[i];
    const auto channel = static_cast<std::uint32_t>(i + 1);
    // The recorder's readers: keep-last and deep, so they never hold back a writer's flow
    // control (the callback below only copies), and compatible with every writer's offer.
    const contract::TopicQos mine =
        record::RecorderQos(contract::QosOf(qos, topic.qos_class), /*best_effort=*/false);
    msg::VisitMessageType(topic.type, [&](auto tag) {
      using T = typename decltype(tag)::type;
      const msg::MessageType type = topic.type;
      auto reader = participant.CreateReader<T>(
          topic.name, mine, [this, i, channel, type, &server](const T& v) {
            ++received_;
            std::uint64_t log_time_ns = 0;
            {
              std::lock_guard<std::mutex> lock(mutex_);
              loss_[i].Add(v.header.source, v.header.seq);
              log_time_ns = run_clock_.LogTime(type, v.header.stamp_ns);
            }
            if (!server.Wanted(channel)) return;
            const std::vector<std::uint8_t> cdr = tp::SerializeCdr(v);
            server.Publish(channel, log_time_ns, cdr.data(), cdr.size());
          });
      readers_.push_back(std::make_unique<TypedReader<T>>(std::move(reader)));
    });
  }
}

DdsFeed::~DdsFeed() { readers_.clear(); }  // no callback runs after this

std::uint64_t DdsFeed::lost() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::uint64_t total = 0;
  for (const record::LossCounter& l : loss_) total += l.lost();
  return total;
}

}  // namespace imp::live
