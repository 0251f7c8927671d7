// Creation and teardown of the Cyclone participant and its topics.

#include "core.h"

#include "config.h"

namespace imp::transport::cyclone_backend {

CycloneCore::CycloneCore(const ParticipantConfig& config)
    : config_(config), domain_(config.domain_id, MakeDomainXml(config)) {
  const QosPtr qos = MakeParticipantQos(config);
  participant_ =
      dds_create_participant(static_cast<dds_domainid_t>(config.domain_id), qos.get(), nullptr);
  if (participant_ < 0) {
    throw TransportError("cannot create Cyclone participant '" + config.name + "' on domain " +
                         std::to_string(config.domain_id) + ": " + dds_strretcode(participant_));
  }
}

CycloneCore::~CycloneCore() { dds_delete(participant_); }

dds_entity_t CycloneCore::GetTopic(const std::string& name,
                                   const dds_topic_descriptor_t* descriptor) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) {
    if (it->second.descriptor != descriptor) {
      throw TransportError("topic '" + name + "' already exists with type " +
                           it->second.descriptor->m_typename + ", not " + descriptor->m_typename);
    }
    return it->second.handle;
  }
  const dds_entity_t topic =
      dds_create_topic(participant_, descriptor, name.c_str(), nullptr, nullptr);
  if (topic < 0) {
    throw TransportError("cannot create Cyclone topic '" + name + "': " + dds_strretcode(topic));
  }
  topics_.emplace(name, TopicEntry{topic, descriptor});
  return topic;
}

}  // namespace imp::transport::cyclone_backend
