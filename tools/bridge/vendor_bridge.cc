#include "bridge/vendor_bridge.h"

#include <optional>
#include <utility>

#include "imp/contract/messages.h"
#include "imp/contract/qos_profile.h"
#include "record/recorder.h"

namespace imp::bridge {

namespace tp = imp::transport;

/// One topic's two directions, of any message type.
struct VendorBridge::Link {
  virtual ~Link() = default;
  virtual BridgeTopicStats Stats() const = 0;
};

template <class T>
struct VendorBridge::TypedLink final : VendorBridge::Link {
  TypedLink(tp::Participant& a, tp::Participant& b, const contract::TopicInfo& topic,
            const contract::QosProfile& qos, const std::set<std::string>& b_sources)
      : name(topic.name), b_sources(b_sources) {
    const contract::TopicQos& offered = contract::QosOf(qos, topic.qos_class);
    const contract::TopicQos reader_qos = record::RecorderQos(offered, /*best_effort=*/false);
    to_a.emplace(a.CreateWriter<T>(name, offered));
    to_b.emplace(b.CreateWriter<T>(name, offered));
    // A sample whose source lives on the far side is one this bridge wrote there itself (or a
    // far-side writer seen twice): forwarding it back would loop.
    from_a.emplace(a.CreateReader<T>(name, reader_qos, [this](const T& v) {
      if (this->b_sources.count(v.header.source) == 0) Forward(*to_b, v, a_to_b);
    }));
    from_b.emplace(b.CreateReader<T>(name, reader_qos, [this](const T& v) {
      if (this->b_sources.count(v.header.source) != 0) Forward(*to_a, v, b_to_a);
    }));
  }
  ~TypedLink() override {
    from_a.reset();  // no callback runs once the readers are gone
    from_b.reset();
  }

  // Runs on a middleware thread: an exception must not escape into the vendor's code.
  void Forward(tp::Writer<T>& to, const T& v, std::atomic<std::uint64_t>& count) {
    try {
      to.Write(v);
      ++count;
    } catch (const tp::TransportError&) {
      ++write_errors;
    }
  }

  BridgeTopicStats Stats() const override { return {name, a_to_b, b_to_a, write_errors}; }

  std::string name;
  std::set<std::string> b_sources;
  std::atomic<std::uint64_t> a_to_b{0}, b_to_a{0}, write_errors{0};
  std::optional<tp::Writer<T>> to_a, to_b;      // declared before the readers that use them
  std::optional<tp::Reader<T>> from_a, from_b;  // and so destroyed after them
};

VendorBridge::VendorBridge(tp::Participant& a, tp::Participant& b, const contract::QosProfile& qos,
                           BridgeOptions options) {
  for (const contract::TopicInfo& topic : options.topics) {
    msg::VisitMessageType(topic.type, [&](auto tag) {
      using T = typename decltype(tag)::type;
      links_.push_back(std::make_unique<TypedLink<T>>(a, b, topic, qos, options.b_sources));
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
