// imp_dds_pingpong's Fast DDS side: the vendor's C++ API and its generated types only.

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <imp_idl_fastdds/impedancePubSubTypes.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>

#include "pingpong/ping_link.h"

namespace imp::pingpong {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

constexpr const char* kLoopback = "127.0.0.1";

Duration_t ToDuration(std::chrono::nanoseconds d) {
  return Duration_t(static_cast<std::int32_t>(d.count() / 1'000'000'000),
                    static_cast<std::uint32_t>(d.count() % 1'000'000'000));
}

Locator_t Udp(std::uint32_t port) {
  Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(locator, kLoopback);
  locator.port = port;
  return locator;
}

// Loopback only, unicast discovery of the first four participants of the domain on this host
// (the RTPS well-known ports: 7400 + 250 domain + 10 + 2 id), no multicast, no shared memory.
dds::DomainParticipantQos ParticipantQos(int domain) {
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  qos.name("imp_dds_pingpong");
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back(kLoopback);
  qos.transport().user_transports.push_back(udp);
  auto& builtin = qos.wire_protocol().builtin;
  builtin.metatrafficUnicastLocatorList.push_back(Udp(0));
  qos.wire_protocol().default_unicast_locator_list.push_back(Udp(0));
  for (std::uint32_t id = 0; id < 4; ++id) {
    builtin.initialPeersList.push_back(
        Udp(7400 + 250 * static_cast<std::uint32_t>(domain) + 10 + 2 * id));
  }
  return qos;
}

template <class EntityQos>
void Periodic(const PeriodicQos& p, EntityQos& qos) {
  qos.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
  qos.deadline().period = ToDuration(p.deadline());
  qos.liveliness().kind = dds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = ToDuration(p.lease());
  qos.liveliness().announcement_period = ToDuration(p.lease() / 3);
  qos.data_sharing().off();
}

// Takes every sample that arrived and reports the valid ones.
template <class Message>
class ArrivalListener : public dds::DataReaderListener {
 public:
  explicit ArrivalListener(OnArrival on_arrival) : on_arrival_(std::move(on_arrival)) {}
  void on_data_available(dds::DataReader* reader) override {
    dds::SampleInfo info;
    while (reader->take_next_sample(&message_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      Report(message_);
    }
  }

 private:
  void Report(const imp_msgs::JointState& m) {
    on_arrival_(m.header().seq(), m.header().stamp_ns());
  }
  void Report(const imp_msgs::JointCommand& m) {
    on_arrival_(m.answered_seq(), m.answered_stamp_ns());
  }
  OnArrival on_arrival_;
  Message message_;
};

class FastDdsLink : public PingLink {
 public:
  FastDdsLink(int domain, Side side, const PeriodicQos& qos, OnArrival on_arrival)
      : side_(side),
        state_type_(new imp_msgs::JointStatePubSubType()),
        command_type_(new imp_msgs::JointCommandPubSubType()) {
    // The system's names, so that the messages are the system's size.
    state_.header().source("joint_io");
    command_.header().source("impedance_controller");
    auto* factory = dds::DomainParticipantFactory::get_instance();
    participant_ = factory->create_participant(domain, ParticipantQos(domain));
    if (participant_ == nullptr) throw std::runtime_error("Fast DDS: cannot create a participant");
    state_type_.register_type(participant_);
    command_type_.register_type(participant_);
    dds::Topic* state = participant_->create_topic(
        "imp_bench/joint_state", state_type_.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    dds::Topic* command = participant_->create_topic(
        "imp_bench/joint_command", command_type_.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    dds::Publisher* publisher = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::Subscriber* subscriber = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (state == nullptr || command == nullptr || publisher == nullptr || subscriber == nullptr) {
      throw std::runtime_error("Fast DDS: cannot create the topics");
    }
    dds::DataWriterQos writer_qos = dds::DATAWRITER_QOS_DEFAULT;
    Periodic(qos, writer_qos);
    dds::DataReaderQos reader_qos = dds::DATAREADER_QOS_DEFAULT;
    Periodic(qos, reader_qos);
    const bool ping = side == Side::kPing;
    if (ping) {
      listener_ = std::make_unique<ArrivalListener<imp_msgs::JointCommand>>(std::move(on_arrival));
    } else {
      listener_ = std::make_unique<ArrivalListener<imp_msgs::JointState>>(std::move(on_arrival));
    }
    writer_ = publisher->create_datawriter(ping ? state : command, writer_qos);
    reader_ = subscriber->create_datareader(ping ? command : state, reader_qos, listener_.get());
    if (writer_ == nullptr || reader_ == nullptr) {
      throw std::runtime_error("Fast DDS: cannot create the writer and reader");
    }
  }
  ~FastDdsLink() override {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  bool Matched() override {
    dds::PublicationMatchedStatus published;
    dds::SubscriptionMatchedStatus subscribed;
    writer_->get_publication_matched_status(published);
    reader_->get_subscription_matched_status(subscribed);
    return published.current_count > 0 && subscribed.current_count > 0;
  }

  void Send(std::uint64_t seq, std::uint64_t stamp_ns) override {
    if (side_ == Side::kPing) {
      state_.header().seq(seq);
      state_.header().stamp_ns(stamp_ns);
      writer_->write(&state_);
    } else {
      command_.header().seq(seq);
      command_.answered_seq(seq);
      command_.answered_stamp_ns(stamp_ns);
      writer_->write(&command_);
    }
  }

 private:
  Side side_;
  dds::TypeSupport state_type_, command_type_;
  dds::DomainParticipant* participant_ = nullptr;
  dds::DataWriter* writer_ = nullptr;
  dds::DataReader* reader_ = nullptr;
  std::unique_ptr<dds::DataReaderListener> listener_;
  imp_msgs::JointState state_;
  imp_msgs::JointCommand command_;
};

}  // namespace

std::unique_ptr<PingLink> MakeFastDdsLink(int domain, Side side, const PeriodicQos& qos,
                                          OnArrival on_arrival) {
  return std::make_unique<FastDdsLink>(domain, side, qos, std::move(on_arrival));
}

}  // namespace imp::pingpong
