// Creation and teardown of the Fast DDS participant and its topics.

#include "core.h"

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <memory>

#include "imp/transport/refusals.h"
#include "qos.h"

namespace imp::transport::fastdds_backend {
namespace {

namespace dds = eprosima::fastdds::dds;

std::string Where(const ParticipantConfig& config) {
  return "Fast DDS participant '" + config.name + "' on domain " + std::to_string(config.domain_id);
}

Guid ToGuid(const eprosima::fastrtps::rtps::GUID_t& g) {
  Guid guid;
  std::memcpy(guid.bytes.data(), g.guidPrefix.value, 12);
  std::memcpy(guid.bytes.data() + 12, g.entityId.value, 4);
  return guid;
}

// The factory, kept for the rest of the process. Fast DDS 2.9's factory destructor, run at exit,
// sleeps 100 ms unconditionally (DomainParticipantFactory.cpp) with no participant left: every
// process paid it, and imp_run, stopping a system's processes one after the other, paid it five
// times per run. Every participant is deleted before exit (FastCore::Destroy), and the factory's
// log thread is joined by its own static's destructor, so nothing is lost by never destroying it.
dds::DomainParticipantFactory* Factory() {
  static const auto* const kept = new std::shared_ptr<dds::DomainParticipantFactory>(
      dds::DomainParticipantFactory::get_shared_instance());
  return kept->get();
}

}  // namespace

void SecurityListener::Trace(const std::string& what) const {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  std::fprintf(stderr, "%s: dds trace %ld.%06ld %s\n", name_.c_str(), static_cast<long>(t.tv_sec),
               t.tv_nsec / 1000, what.c_str());
}

void SecurityListener::onParticipantAuthentication(
    dds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  const bool refused =
      info.status ==
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT;
  const std::string guid = ToString(ToGuid(info.guid));
  if (trace_) Trace((refused ? "unauthorized " : "authorized ") + guid);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.erase(guid);
    settled_.insert(guid);
  }
  if (refused) detail::CountRefusal(name_, guid);
}

std::vector<std::string> SecurityListener::Unauthenticated() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> names;
  for (const auto& [guid, name] : pending_) names.push_back(name);
  return names;
}

void SecurityListener::on_participant_discovery(
    dds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  const std::string guid = ToString(ToGuid(info.info.m_guid));
  const std::string name = info.info.m_participantName.to_string();
  if (secure_) {  // Fast DDS reports the discovery first, the authentication after it
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.status == Status::DISCOVERED_PARTICIPANT && settled_.count(guid) == 0)
      pending_.try_emplace(guid, name);
    if (info.status == Status::REMOVED_PARTICIPANT || info.status == Status::DROPPED_PARTICIPANT) {
      pending_.erase(guid);
      settled_.erase(guid);  // a participant found again is authenticated again
    }
  }
  if (!trace_) return;
  static const char* const kStatus[] = {"discovered", "changed", "removed", "dropped", "ignored"};
  const auto status = static_cast<unsigned>(info.status);
  Trace(std::string("participant ") + (status < 5 ? kStatus[status] : "?") + " " + guid + " '" +
        name + "'");
}

void SecurityListener::on_subscriber_discovery(
    dds::DomainParticipant*, eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) {
  if (!trace_) return;
  Trace("reader status " + std::to_string(static_cast<int>(info.status)) + " " +
        ToString(ToGuid(info.info.guid())) + " " + info.info.topicName().to_string());
}

void SecurityListener::on_publisher_discovery(
    dds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  if (!trace_) return;
  Trace("writer status " + std::to_string(static_cast<int>(info.status)) + " " +
        ToString(ToGuid(info.info.guid())) + " " + info.info.topicName().to_string());
}

FastCore::FastCore(const ParticipantConfig& config)
    : config_(config), id_(config.domain_id, config.max_participants_per_host) {
  dds::DomainParticipantFactory* factory = Factory();
  // The security callbacks only: StatusMask::none() leaves every DDS status to the endpoints'
  // own listeners (Fast DDS calls onParticipantAuthentication whatever the mask).
  const bool trace = std::getenv("IMP_DDS_TRACE") != nullptr;
  if (!config.security_folder.empty() || trace) {
    listener_ =
        std::make_unique<SecurityListener>(config.name, !config.security_folder.empty(), trace);
  }
  participant_ = factory->create_participant(static_cast<dds::DomainId_t>(config.domain_id),
                                             MakeParticipantQos(config, id_.id()), listener_.get(),
                                             dds::StatusMask::none());
  id_.Bound();  // its sockets are bound (or it failed): the next process may probe
  if (participant_ == nullptr) throw TransportError("cannot create " + Where(config));
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    Destroy();
    throw TransportError("cannot create publisher/subscriber of " + Where(config));
  }
}

FastCore::~FastCore() { Destroy(); }

void FastCore::Destroy() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  Factory()->delete_participant(participant_);
  participant_ = nullptr;
}

dds::Topic* FastCore::GetTopic(const std::string& name, dds::TypeSupport type) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string type_name = type.get_type_name();
  if (dds::TopicDescription* existing = participant_->lookup_topicdescription(name)) {
    if (existing->get_type_name() != type_name) {
      throw TransportError("topic '" + name + "' already exists with type " +
                           existing->get_type_name() + ", not " + type_name);
    }
    return static_cast<dds::Topic*>(existing);
  }
  if (participant_->find_type(type_name).empty() &&
      type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw TransportError("cannot register type " + type_name + " with " + Where(config_));
  }
  dds::Topic* topic = participant_->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw TransportError("cannot create topic '" + name + "'");
  return topic;
}

}  // namespace imp::transport::fastdds_backend
