// A participant an intruder could write from idl/impedance.idl alone, on Fast DDS's own API (no
// code of this project's transport): it joins the domain over loopback without certificates,
// subscribes imp/joint_state, offers imp/joint_command and, for DURATION_S seconds, counts what
// matches and what it receives. Prints {"matched_writers": N, "matched_readers": M, "samples": K}.
//
// Usage: plain_fastdds_probe DOMAIN DURATION_S

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <memory>
#include <thread>

#include "imp_idl_fastdds/impedancePubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

namespace {

/// Counts matched writers and received JointStates.
class StateListener : public fdds::DataReaderListener {
 public:
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& s) override {
    if (s.current_count_change > 0) ++matched;
  }
  void on_data_available(fdds::DataReader* reader) override {
    imp_msgs::JointState state;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&state, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) ++samples;
    }
  }
  std::atomic<int> matched{0};
  std::atomic<int> samples{0};
};

/// Counts matched readers of the offered JointCommand.
class CommandListener : public fdds::DataWriterListener {
 public:
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    if (s.current_count_change > 0) ++matched;
  }
  std::atomic<int> matched{0};
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: plain_fastdds_probe DOMAIN DURATION_S\n");
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const double duration_s = std::atof(argv[2]);

  // Loopback UDP, unicast discovery at the well-known ports of the first 10 participants.
  fdds::DomainParticipantQos pqos = fdds::PARTICIPANT_QOS_DEFAULT;
  pqos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  pqos.transport().user_transports.push_back(udp);
  for (int index = 0; index < 10; ++index) {
    Locator_t peer;
    peer.kind = LOCATOR_KIND_UDPv4;
    IPLocator::setIPv4(peer, "127.0.0.1");
    peer.port = static_cast<std::uint32_t>(7400 + 250 * domain + 10 + 2 * index);
    pqos.wire_protocol().builtin.initialPeersList.push_back(peer);
  }
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* participant = factory->create_participant(domain, pqos);
  if (participant == nullptr) return 1;
  fdds::TypeSupport state_type(new imp_msgs::JointStatePubSubType());
  fdds::TypeSupport command_type(new imp_msgs::JointCommandPubSubType());
  state_type.register_type(participant);
  command_type.register_type(participant);
  fdds::Topic* state_topic = participant->create_topic(
      "imp/joint_state", state_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Topic* command_topic = participant->create_topic(
      "imp/joint_command", command_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);

  // QoS that matches any writer (best effort, volatile) and any reader of the system.
  StateListener states;
  CommandListener commands;
  fdds::DataReaderQos rqos = fdds::DATAREADER_QOS_DEFAULT;
  rqos.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
  rqos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  fdds::DataWriterQos wqos = fdds::DATAWRITER_QOS_DEFAULT;
  wqos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  wqos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  wqos.liveliness().kind = fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS;  // within lockstep's 10 s lease
  wqos.liveliness().lease_duration = eprosima::fastrtps::Duration_t(5, 0);
  wqos.liveliness().announcement_period = eprosima::fastrtps::Duration_t(1, 0);
  wqos.deadline().period = eprosima::fastrtps::Duration_t(1, 0);  // within lockstep's 2 s
  wqos.data_sharing().off();
  rqos.data_sharing().off();
  fdds::Subscriber* subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  fdds::Publisher* publisher = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::DataReader* reader = subscriber->create_datareader(state_topic, rqos, &states);
  fdds::DataWriter* writer = publisher->create_datawriter(command_topic, wqos, &commands);
  if (reader == nullptr || writer == nullptr) return 1;

  std::this_thread::sleep_for(std::chrono::duration<double>(duration_s));  // the observation
  std::printf("{\"matched_writers\":%d,\"matched_readers\":%d,\"samples\":%d}\n",
              states.matched.load(), commands.matched.load(), states.samples.load());
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return 0;
}
