// Fast DDS QoS: transports and discovery locators of the participant, and endpoint QoS.

#include "qos.h"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <memory>

#include "../src/common.h"
#include "imp/transport/security.h"

namespace imp::transport::fastdds_backend {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

constexpr const char* kLoopback = "127.0.0.1";
constexpr std::chrono::milliseconds kMinDeadline{2};  // see FillCommon

Locator_t UdpLocator(const std::string& address, int port) {
  Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(locator, address);
  locator.port = static_cast<std::uint32_t>(port);
  return locator;
}

Duration_t ToDuration(std::chrono::nanoseconds ns) {
  const auto count = ns.count();
  return Duration_t(static_cast<std::int32_t>(count / 1000000000),
                    static_cast<std::uint32_t>(count % 1000000000));
}

}  // namespace

std::chrono::nanoseconds ReaderTimerPeriod(std::chrono::nanoseconds deadline) {
  // The timer fires after floor(period - ε) ms: ask for the next whole millisecond above the
  // deadline, less 1 µs, so that it fires no earlier than the deadline and at most 1 ms later.
  // A longer requested period stays compatible with any writer offering the deadline itself.
  using std::chrono::milliseconds;
  const auto whole = std::chrono::ceil<milliseconds>(deadline);
  return whole + milliseconds(1) - std::chrono::microseconds(1);
}

namespace {

template <class EndpointQos>
void FillCommon(const contract::TopicQos& qos, EndpointQos& out) {
  out.reliability().kind =
      qos.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  out.durability().kind =
      qos.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  if (qos.history_depth == 0) {
    out.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  } else {
    out.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    out.history().depth = qos.history_depth;
  }
  if (qos.deadline) {
    // Fast DDS 2.9 re-arms its deadline timer with the time left rounded down to whole
    // milliseconds; below 2 ms that is 0 ms after every miss, a busy loop (seen: SCHED_FIFO
    // processes starving the machine). Refuse instead.
    if (*qos.deadline < kMinDeadline) {
      throw TransportError("deadline " + std::to_string(qos.deadline->count() / 1000) +
                           " us is below the 2 ms Fast DDS can time");
    }
    out.deadline().period = ToDuration(*qos.deadline);
  }
  if (qos.liveliness_lease) {
    out.liveliness().kind = qos.liveliness_kind == contract::LivelinessKind::kManualByTopic
                                ? dds::MANUAL_BY_TOPIC_LIVELINESS_QOS
                                : dds::AUTOMATIC_LIVELINESS_QOS;
    out.liveliness().lease_duration = ToDuration(*qos.liveliness_lease);
    out.liveliness().announcement_period = ToDuration(*qos.liveliness_lease / 3);
  }
  out.data_sharing().off();  // shared memory is Fast DDS only; all traffic goes over UDP
}

// A discovery-server client: PDP only with the servers (server i has the default prefix of
// id i, as `fastdds discovery -i i`), listening on `bound`; no initial peers, no multicast.
void MakeDiscoveryClient(const ParticipantConfig& config, const std::string& bound,
                         eprosima::fastrtps::rtps::BuiltinAttributes& builtin) {
  namespace rtps = eprosima::fastdds::rtps;
  builtin.discovery_config.discoveryProtocol =
      eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
  builtin.metatrafficUnicastLocatorList.push_back(UdpLocator(bound, 0));
  int id = 0;
  for (const std::string& text : config.discovery_servers) {
    const detail::UdpEndpoint server = detail::ParseDiscoveryServer(text);
    rtps::RemoteServerAttributes remote;
    if (!rtps::get_server_client_default_guidPrefix(id++, remote.guidPrefix)) {
      throw TransportError("discovery server '" + text + "': too many servers");
    }
    remote.metatrafficUnicastLocatorList.push_back(UdpLocator(server.address, server.port));
    builtin.discovery_config.m_DiscoveryServers.push_back(remote);
  }
}

// The builtin plugins of DDS Security with the identity's files (Fast DDS reads "file://PATH"
// URIs only, where Cyclone also takes "file:PATH").
void AddSecurity(const SecurityFiles& files, dds::DomainParticipantQos& qos) {
  auto& properties = qos.properties().properties();
  const auto add = [&properties](const std::string& name, const std::string& value) {
    properties.emplace_back(name, value);
  };
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  add("dds.sec.auth.plugin", "builtin.PKI-DH");
  add(auth + "identity_ca", "file://" + files.identity_ca);
  add(auth + "identity_certificate", "file://" + files.certificate);
  add(auth + "private_key", "file://" + files.private_key);
  if (!files.identity_crl.empty()) add(auth + "identity_crl", "file://" + files.identity_crl);
  add("dds.sec.access.plugin", "builtin.Access-Permissions");
  add(access + "permissions_ca", "file://" + files.permissions_ca);
  add(access + "governance", "file://" + files.governance);
  add(access + "permissions", "file://" + files.permissions);
  add("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace

dds::DomainParticipantQos MakeParticipantQos(const ParticipantConfig& config, int participant_id) {
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  qos.name(config.name);
  qos.wire_protocol().participant_id = participant_id;
  qos.transport().use_builtin_transports = false;
  if (!config.security_folder.empty()) AddSecurity(SecurityFilesIn(config.security_folder), qos);

  // One address for every socket: loopback, or the chosen interface.
  const std::string bound = config.loopback_only ? kLoopback : config.interface_address;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  if (!bound.empty()) udp->interfaceWhiteList.emplace_back(bound);
  if (config.socket_receive_buffer_bytes > 0) {
    udp->receiveBufferSize = static_cast<std::uint32_t>(config.socket_receive_buffer_bytes);
  }
  qos.transport().user_transports.push_back(udp);

  auto& builtin = qos.wire_protocol().builtin;
  if (!config.discovery_servers.empty()) {  // bound is never empty here (ValidateConfig)
    MakeDiscoveryClient(config, bound, builtin);
    qos.wire_protocol().default_unicast_locator_list.push_back(UdpLocator(bound, 0));
    return qos;
  }
  std::vector<std::string> peers = config.unicast_peers;
  const bool multicast = bound.empty() || (!config.loopback_only && config.allow_multicast);
  if (!bound.empty()) {
    // Explicit unicast listening locators (port 0: Fast DDS fills in the well-known port of its
    // participant id) suppress the default multicast locators.
    builtin.metatrafficUnicastLocatorList.push_back(UdpLocator(bound, 0));
    qos.wire_protocol().default_unicast_locator_list.push_back(UdpLocator(bound, 0));
    peers.insert(peers.begin(), bound);
  }
  if (multicast && !bound.empty()) {
    // Listen for, and send, multicast SPDP too (default group of the domain).
    builtin.metatrafficMulticastLocatorList.push_back(
        UdpLocator("239.255.0.1", 7400 + 250 * config.domain_id));
  }
  if (multicast && !peers.empty()) {
    // Initial peers replace the default multicast peer; keep it next to the unicast ones.
    builtin.initialPeersList.push_back(UdpLocator("239.255.0.1", 7400 + 250 * config.domain_id));
  }
  for (const std::string& peer : peers) {
    for (int index = 0; index < config.max_participants_per_host; ++index) {
      builtin.initialPeersList.push_back(
          UdpLocator(peer, detail::DiscoveryUnicastPort(config.domain_id, index)));
    }
  }
  return qos;
}

dds::DataWriterQos MakeWriterQos(const contract::TopicQos& qos) {
  dds::DataWriterQos out = dds::DATAWRITER_QOS_DEFAULT;
  FillCommon(qos, out);
  // Fast DDS heartbeats every 3 s by default, so a lost reliable sample (the run command over a
  // lossy link, seen: the force sensor starting 3 or 6 s late) is repaired seconds later;
  // Cyclone heartbeats at about 100 ms. 50 ms costs a few packets per second per writer.
  out.reliable_writer_qos().times.heartbeatPeriod = Duration_t(0, 50000000);
  return out;
}

dds::DataReaderQos MakeReaderQos(const contract::TopicQos& qos) {
  dds::DataReaderQos out = dds::DATAREADER_QOS_DEFAULT;
  FillCommon(qos, out);
  if (qos.deadline) out.deadline().period = ToDuration(ReaderTimerPeriod(*qos.deadline));
  return out;
}

}  // namespace imp::transport::fastdds_backend
