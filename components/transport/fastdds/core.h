#pragma once

// FastCore owns one Fast DDS DomainParticipant with its publisher and subscriber. It is shared by
// the participant object and every endpoint, and deletes all DDS entities when the last owner goes.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "imp/transport/transport.h"
#include "participant_id.h"
#include "src/linger.h"

namespace imp::transport::fastdds_backend {

/// The participant's listener for what DDS Security reports: a remote participant that failed
/// authentication or whose permissions did not validate is counted (refusals.h) and logged; one
/// discovered and neither authorized nor refused yet is listed (Unauthenticated).
/// With IMP_DDS_TRACE set in the environment it also prints every discovery and
/// authentication event on stderr (remote participant, endpoint and topic), to tell a
/// participant never discovered from one discovered but never authenticated or matched.
class SecurityListener final : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  /// `secure`: the participant has DDS Security (else only the trace is of use).
  SecurityListener(std::string name, bool secure, bool trace)
      : name_(std::move(name)), secure_(secure), trace_(trace) {}
  /// Names of the participants discovered and neither authorized nor refused yet.
  std::vector<std::string> Unauthenticated() const;
  void onParticipantAuthentication(
      eprosima::fastdds::dds::DomainParticipant* participant,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;

 private:
  void Trace(const std::string& what) const;
  std::string name_;
  bool secure_, trace_;
  mutable std::mutex mutex_;
  std::map<std::string, std::string> pending_;  ///< GUID → name, guarded by mutex_
  std::set<std::string> settled_;               ///< GUIDs authorized or refused, by mutex_
};

/// Shared owner of a Fast DDS participant, its single publisher and subscriber, and its topics.
class FastCore {
 public:
  explicit FastCore(const ParticipantConfig& config);
  ~FastCore();
  FastCore(const FastCore&) = delete;
  FastCore& operator=(const FastCore&) = delete;

  /// Returns the topic `name`, creating it (and registering `type`) on first use.
  eprosima::fastdds::dds::Topic* GetTopic(const std::string& name,
                                          eprosima::fastdds::dds::TypeSupport type);

  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  const ParticipantConfig& config() const { return config_; }
  /// Participant::Unauthenticated (security only).
  std::vector<std::string> Unauthenticated() const {
    return listener_ ? listener_->Unauthenticated() : std::vector<std::string>{};
  }
  /// What the writers may still wait for acknowledgments as they are deleted (linger.h).
  detail::LingerBudget& linger() { return linger_; }

 private:
  void Destroy();

  ParticipantConfig config_;
  ParticipantIdLease id_;
  detail::LingerBudget linger_{detail::kWriterLinger};
  std::mutex mutex_;
  std::unique_ptr<SecurityListener> listener_;  ///< with security only; outlives participant_
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
};

}  // namespace imp::transport::fastdds_backend
