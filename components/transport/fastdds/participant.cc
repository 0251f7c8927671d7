// The Fast DDS implementation of Participant.

#include "../src/backends.h"
#include "../src/common.h"
#include "core.h"
#include "endpoints.h"

namespace imp::transport {
namespace fastdds_backend {
namespace {

/// Participant backed by a shared FastCore; endpoints share ownership of the core.
class FastParticipant final : public Participant {
 public:
  explicit FastParticipant(const ParticipantConfig& config)
      : core_(std::make_shared<FastCore>(config)) {}

  Vendor vendor() const override { return Vendor::kFastDds; }
  int domain_id() const override { return core_->config().domain_id; }

 protected:
  std::unique_ptr<detail::WriterImpl> CreateWriterImpl(MessageType type, const std::string& topic,
                                                       const TopicQos& qos) override {
    detail::ValidateQos(qos, topic);
    return detail::VisitMessageType(type, [&](auto tag) -> std::unique_ptr<detail::WriterImpl> {
      using V = typename decltype(tag)::type;
      return std::make_unique<FastWriter<V>>(core_, topic, qos);
    });
  }

  std::unique_ptr<detail::ReaderImpl> CreateReaderImpl(MessageType type, const std::string& topic,
                                                       const TopicQos& qos,
                                                       detail::UntypedCallback on_data) override {
    detail::ValidateQos(qos, topic);
    return detail::VisitMessageType(type, [&](auto tag) -> std::unique_ptr<detail::ReaderImpl> {
      using V = typename decltype(tag)::type;
      return std::make_unique<FastReader<V>>(core_, topic, qos, std::move(on_data));
    });
  }

 private:
  std::shared_ptr<FastCore> core_;
};

}  // namespace
}  // namespace fastdds_backend

std::unique_ptr<Participant> detail::CreateFastDdsParticipant(const ParticipantConfig& config) {
  return std::make_unique<fastdds_backend::FastParticipant>(config);
}

}  // namespace imp::transport
