// The Cyclone DDS implementation of Participant.

#include "../src/backends.h"
#include "../src/common.h"
#include "core.h"
#include "endpoints.h"

namespace imp::transport {
namespace cyclone_backend {
namespace {

/// Participant backed by a shared CycloneCore; endpoints share ownership of the core.
class CycloneParticipant final : public Participant {
 public:
  explicit CycloneParticipant(const ParticipantConfig& config)
      : core_(std::make_shared<CycloneCore>(config)) {}

  Vendor vendor() const override { return Vendor::kCyclone; }
  int domain_id() const override { return core_->config().domain_id; }

 protected:
  std::unique_ptr<detail::WriterImpl> CreateWriterImpl(MessageType type, const std::string& topic,
                                                       const TopicQos& qos) override {
    detail::ValidateQos(qos, topic);
    return detail::VisitMessageType(type, [&](auto tag) -> std::unique_ptr<detail::WriterImpl> {
      using V = typename decltype(tag)::type;
      return std::make_unique<CycloneWriter<V>>(core_, topic, qos);
    });
  }

  std::unique_ptr<detail::ReaderImpl> CreateReaderImpl(MessageType type, const std::string& topic,
                                                       const TopicQos& qos,
                                                       detail::UntypedCallback on_data) override {
    detail::ValidateQos(qos, topic);
    return detail::VisitMessageType(type, [&](auto tag) -> std::unique_ptr<detail::ReaderImpl> {
      using V = typename decltype(tag)::type;
      return std::make_unique<CycloneReader<V>>(core_, topic, qos, std::move(on_data));
    });
  }

 private:
  std::shared_ptr<CycloneCore> core_;
};

}  // namespace
}  // namespace cyclone_backend

std::unique_ptr<Participant> detail::CreateCycloneParticipant(const ParticipantConfig& config) {
  return std::make_unique<cyclone_backend::CycloneParticipant>(config);
}

}  // namespace imp::transport
