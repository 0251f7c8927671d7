// Whether Fast DDS's own discovery server works with DDS Security, on Fast DDS's API alone (no
// code of this project's transport): a participant with an identity folder of `imp_deploy keys`
// (or "-": none) on loopback, as the discovery server, as its client, or with simple discovery. A
// client or simple participant writes (or reads) imp/joint_command for SECONDS and prints
// {"prefix": "...", "authorized": A, "matched": M}: A = remote participants whose authentication
// handshake succeeded, M = matched readers (or writers). The server prints its GUID prefix
// (which DDS Security derives from its certificate) on its first line, then serves for SECONDS.
//
// Usage: secure_ds_probe server KEYDIR DOMAIN SECONDS PORT
//        secure_ds_probe client KEYDIR DOMAIN SECONDS PORT writer|reader SERVER_PREFIX
//        secure_ds_probe simple KEYDIR DOMAIN SECONDS PORT writer|reader

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include "imp_idl_fastdds/impedancePubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

/// Counts successful authentications and matched endpoints.
class Counter : public fdds::DomainParticipantListener {
 public:
  void onParticipantAuthentication(fdds::DomainParticipant*,
                                   rtps::ParticipantAuthenticationInfo&& info) override {
    if (info.status == rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) ++authorized;
  }
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    if (s.current_count_change > 0) ++matched;
  }
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& s) override {
    if (s.current_count_change > 0) ++matched;
  }
  std::atomic<int> authorized{0};
  std::atomic<int> matched{0};
};

/// The builtin DDS Security plugins with the identity folder `keys` (as the project's
/// transport sets them).
void AddSecurity(const std::string& keys, fdds::DomainParticipantQos& qos) {
  auto& p = qos.properties().properties();
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back(auth + "identity_ca", "file://" + keys + "/identity_ca.pem");
  p.emplace_back(auth + "identity_certificate", "file://" + keys + "/cert.pem");
  p.emplace_back(auth + "private_key", "file://" + keys + "/key.pem");
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back(access + "permissions_ca", "file://" + keys + "/permissions_ca.pem");
  p.emplace_back(access + "governance", "file://" + keys + "/governance.p7s");
  p.emplace_back(access + "permissions", "file://" + keys + "/permissions.p7s");
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

rtps::Locator_t Loopback(std::uint32_t port) {
  rtps::Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(l, "127.0.0.1");
  l.port = port;
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  const bool server = mode == "server", client = mode == "client", simple = mode == "simple";
  if (!((server && argc == 6) || (client && argc == 8) || (simple && argc == 7))) {
    std::fprintf(stderr,
                 "usage: secure_ds_probe server KEYDIR DOMAIN SECONDS PORT\n"
                 "       secure_ds_probe client KEYDIR DOMAIN SECONDS PORT writer|reader PREFIX\n"
                 "       secure_ds_probe simple KEYDIR DOMAIN SECONDS PORT writer|reader\n");
    return 2;
  }
  const int domain = std::atoi(argv[3]);
  const double seconds = std::atof(argv[4]);
  const auto port = static_cast<std::uint32_t>(std::atoi(argv[5]));

  fdds::DomainParticipantQos qos = fdds::PARTICIPANT_QOS_DEFAULT;
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  qos.transport().user_transports.push_back(udp);
  if (std::string(argv[2]) != "-") AddSecurity(argv[2], qos);
  auto& builtin = qos.wire_protocol().builtin;
  if (server) {  // server id 0's prefix, as `fastdds discovery -i 0`
    builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::SERVER;
    rtps::get_server_client_default_guidPrefix(0, qos.wire_protocol().prefix);
    builtin.metatrafficUnicastLocatorList.push_back(Loopback(port));
  } else if (client) {
    builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
    rtps::RemoteServerAttributes remote;
    std::istringstream(argv[7]) >> remote.guidPrefix;
    remote.metatrafficUnicastLocatorList.push_back(Loopback(port));
    builtin.discovery_config.m_DiscoveryServers.push_back(remote);
  } else {  // simple discovery, unicast to the first participants' well-known ports
    for (int index = 0; index < 4; ++index) {
      builtin.initialPeersList.push_back(
          Loopback(static_cast<std::uint32_t>(7400 + 250 * domain + 10 + 2 * index)));
    }
  }
  Counter counter;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* participant =
      factory->create_participant(domain, qos, &counter, fdds::StatusMask::all());
  if (participant == nullptr) return 1;
  std::ostringstream prefix;
  prefix << participant->guid().guidPrefix;
  if (server) {
    std::printf("%s\n", prefix.str().c_str());
    std::fflush(stdout);
  } else {
    fdds::TypeSupport type(new imp_msgs::JointCommandPubSubType());
    type.register_type(participant);
    fdds::Topic* topic = participant->create_topic("imp/joint_command", type.get_type_name(),
                                                   fdds::TOPIC_QOS_DEFAULT);
    const bool writer = std::string(argv[6]) == "writer";
    bool made = false;
    if (writer) {
      made = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)
                 ->create_datawriter(topic, fdds::DATAWRITER_QOS_DEFAULT, &counter) != nullptr;
    } else {
      made = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)
                 ->create_datareader(topic, fdds::DATAREADER_QOS_DEFAULT, &counter) != nullptr;
    }
    if (!made) return 1;
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));  // the observation
  if (!server) {
    std::printf("{\"prefix\":\"%s\",\"authorized\":%d,\"matched\":%d}\n", prefix.str().c_str(),
                counter.authorized.load(), counter.matched.load());
  }
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return 0;
}
