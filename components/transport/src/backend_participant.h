#pragma once

// The Participant both backends share: a core (the vendor's participant, shared with every
// endpoint) and endpoint templates instantiated per message type.

#include <memory>
#include <string>
#include <utility>

#include "common.h"
#include "imp/transport/transport.h"

namespace imp::transport::detail {

/// `Core` is constructed from the ParticipantConfig; `WriterT<V>` / `ReaderT<V>` are built from
/// (core, topic, qos[, callback]) for every value type V.
template <Vendor kVendor, class Core, template <class> class WriterT,
          template <class> class ReaderT>
class BackendParticipant final : public Participant {
 public:
  explicit BackendParticipant(const ParticipantConfig& config)
      : core_(std::make_shared<Core>(config)) {}

  Vendor vendor() const override { return kVendor; }
  int domain_id() const override { return core_->config().domain_id; }
  std::vector<std::string> Unauthenticated() const override { return core_->Unauthenticated(); }

 protected:
  std::unique_ptr<WriterImpl> CreateWriterImpl(msg::MessageType type, const std::string& topic,
                                               const contract::TopicQos& qos) override {
    ValidateQos(qos, topic);
    return msg::VisitMessageType(type, [&](auto tag) -> std::unique_ptr<WriterImpl> {
      using V = typename decltype(tag)::type;
      return std::make_unique<WriterT<V>>(core_, topic, qos);
    });
  }

  std::unique_ptr<ReaderImpl> CreateReaderImpl(msg::MessageType type, const std::string& topic,
                                               const contract::TopicQos& qos,
                                               UntypedCallback on_data) override {
    ValidateQos(qos, topic);
    return msg::VisitMessageType(type, [&](auto tag) -> std::unique_ptr<ReaderImpl> {
      using V = typename decltype(tag)::type;
      return std::make_unique<ReaderT<V>>(core_, topic, qos, std::move(on_data));
    });
  }

 private:
  std::shared_ptr<Core> core_;
};

}  // namespace imp::transport::detail
