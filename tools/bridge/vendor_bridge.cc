#include "bridge/vendor_bridge.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "imp/contract/messages.h"
#include "imp/contract/qos_profile.h"
#include "record/recorder.h"
#include "record/topic_filter.h"

namespace imp::bridge {

namespace tp = imp::transport;

/// One topic's two directions, of any message type.
struct VendorBridge::Link {
  virtual ~Link() = default;
  virtual BridgeTopicStats Stats() const = 0;
};

/// One direction of one topic: samples queued by a reader's callback, written in order by a
/// thread of its own. A middleware callback must not call into the other vendor: Cyclone delivers
/// a write to a local reader within dds_write, serialising listeners per reader, and Fast DDS
/// calls a listener holding its reader's lock, so a Cyclone callback writing to Fast DDS while a
/// Fast DDS callback writes to Cyclone (both bridge readers also see the bridge's own writes)
/// would wait on each other for ever.
namespace {

template <class T>
class Forwarder {
 public:
  Forwarder(tp::Writer<T>& to, std::atomic<std::uint64_t>& count,
            std::atomic<std::uint64_t>& write_errors)
      : to_(to), count_(count), write_errors_(write_errors), thread_([this] { Run(); }) {}
  /// Writes what is queued, then stops.
  ~Forwarder() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    changed_.notify_one();
    thread_.join();
  }
  Forwarder(const Forwarder&) = delete;
  Forwarder& operator=(const Forwarder&) = delete;

  /// Queues `v` for writing; called on a middleware thread, returns without blocking on DDS.
  void Push(const T& v) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(v);
    }
    changed_.notify_one();
  }

 private:
  void Run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      changed_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stop_ and nothing left
      T v = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();  // the write may deliver to a local reader, whose callback may Push
      try {
        to_.Write(v);
        ++count_;
      } catch (const tp::TransportError&) {
        ++write_errors_;
      }
      lock.lock();
    }
  }

  tp::Writer<T>& to_;
  std::atomic<std::uint64_t>& count_;
  std::atomic<std::uint64_t>& write_errors_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<T> queue_;
  bool stop_ = false;
  std::thread thread_;  // last: starts once the rest exists
};

}  // namespace

std::pair<bool, bool> Directions(const contract::TopicInfo& topic, const BridgeOptions& options) {
  if (!options.contract_directions || topic.publishers[0] == '\0') return {true, true};
  bool a_to_b = false, b_to_a = false;
  for (const std::string& p : record::SplitPatterns(topic.publishers, topic.name)) {
    (options.b_sources.count(p) != 0 ? b_to_a : a_to_b) = true;
  }
  return {a_to_b, b_to_a};
}

template <class T>
struct VendorBridge::TypedLink final : VendorBridge::Link {
  TypedLink(tp::Participant& a, tp::Participant& b, const contract::TopicInfo& topic,
            const contract::QosProfile& qos, const BridgeOptions& options)
      : name(topic.name), b_sources(options.b_sources) {
    const contract::TopicQos& offered = contract::QosOf(qos, topic.qos_class);
    const contract::TopicQos reader_qos = record::RecorderQos(offered, /*best_effort=*/false);
    const auto [forward_a_to_b, forward_b_to_a] = Directions(topic, options);
    // Each way: the far side's writer, the forwarder that writes to it, the near side's reader
    // that queues to the forwarder. A sample whose source lives on the far side is one this
    // bridge wrote there itself (or a far-side writer seen twice): forwarding it back would loop.
    if (forward_a_to_b) {
      to_b.emplace(b.CreateWriter<T>(name, offered));
      a_forwarder.emplace(*to_b, a_to_b, write_errors);
      from_a.emplace(a.CreateReader<T>(name, reader_qos, [this](const T& v) {
        if (this->b_sources.count(v.header.source) == 0) a_forwarder->Push(v);
      }));
    }
    if (forward_b_to_a) {
      to_a.emplace(a.CreateWriter<T>(name, offered));
      b_forwarder.emplace(*to_a, b_to_a, write_errors);
      from_b.emplace(b.CreateReader<T>(name, reader_qos, [this](const T& v) {
        if (this->b_sources.count(v.header.source) != 0) b_forwarder->Push(v);
      }));
    }
  }
  ~TypedLink() override {
    from_a.reset();  // no callback runs once the readers are gone
    from_b.reset();
    a_forwarder.reset();  // then what they queued is written
    b_forwarder.reset();
  }

  BridgeTopicStats Stats() const override { return {name, a_to_b, b_to_a, write_errors}; }

  std::string name;
  std::set<std::string> b_sources;
  std::atomic<std::uint64_t> a_to_b{0}, b_to_a{0}, write_errors{0};
  std::optional<tp::Writer<T>> to_a, to_b;               // declared before the forwarders
  std::optional<Forwarder<T>> a_forwarder, b_forwarder;  // that write to them, and those
  std::optional<tp::Reader<T>> from_a, from_b;           // before the readers that queue to them
};

VendorBridge::VendorBridge(tp::Participant& a, tp::Participant& b, const contract::QosProfile& qos,
                           BridgeOptions options) {
  for (const contract::TopicInfo& topic : options.topics) {
    msg::VisitMessageType(topic.type, [&](auto tag) {
      using T = typename decltype(tag)::type;
      links_.push_back(std::make_unique<TypedLink<T>>(a, b, topic, qos, options));
    });
  }
}

VendorBridge::~VendorBridge() = default;

std::vector<BridgeTopicStats> VendorBridge::Stats() const {
  std::vector<BridgeTopicStats> out;
  for (const auto& link : links_) out.push_back(link->Stats());
  return out;
}

}  // namespace imp::bridge
