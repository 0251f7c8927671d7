#pragma once

// CycloneCore owns one Cyclone DDS participant (and a lease on its domain). It is shared by the
// participant object and every endpoint; the last owner deletes the participant and with it
// every contained entity.

#include <dds/dds.h>

#include <map>
#include <mutex>
#include <string>

#include "domain.h"
#include "imp/transport/transport.h"

namespace imp::transport::cyclone_backend {

/// Shared owner of a Cyclone participant and its topics.
class CycloneCore {
 public:
  explicit CycloneCore(const ParticipantConfig& config);
  ~CycloneCore();
  CycloneCore(const CycloneCore&) = delete;
  CycloneCore& operator=(const CycloneCore&) = delete;

  /// Returns the topic `name` of type `descriptor`, creating it on first use.
  dds_entity_t GetTopic(const std::string& name, const dds_topic_descriptor_t* descriptor);

  dds_entity_t participant() const { return participant_; }
  const ParticipantConfig& config() const { return config_; }
  /// Cyclone 0.10 has no authentication callback: nothing to report.
  std::vector<std::string> Unauthenticated() const { return {}; }

 private:
  struct TopicEntry {
    dds_entity_t handle;
    const dds_topic_descriptor_t* descriptor;
  };

  ParticipantConfig config_;
  DomainLease domain_;
  dds_entity_t participant_ = 0;
  std::mutex mutex_;
  std::map<std::string, TopicEntry> topics_;
};

}  // namespace imp::transport::cyclone_backend
