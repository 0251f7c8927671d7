// Cyclone DDS domain XML and endpoint QoS.

#include "config.h"

#include <sstream>

#include "imp/transport/security.h"

namespace imp::transport::cyclone_backend {
namespace {

// Where Debian's libddsc0debian keeps the security plugins (CMake: IMP_CYCLONE_PLUGIN_DIR).
constexpr const char* kCyclonePluginDir = IMP_CYCLONE_PLUGIN_DIR "/";

}  // namespace

std::string MakeDomainXml(const ParticipantConfig& config) {
  if (!config.discovery_servers.empty()) {
    throw TransportError("participant '" + config.name +
                         "': Cyclone DDS has no discovery-server client (use unicast peers)");
  }
  std::ostringstream xml;
  xml << "<CycloneDDS><Domain Id=\"any\"><General>";
  const std::string bound = config.loopback_only ? "127.0.0.1" : config.interface_address;
  if (!bound.empty()) {
    const bool multicast = !config.loopback_only && config.allow_multicast;
    xml << "<Interfaces><NetworkInterface address=\"" << bound << "\"/></Interfaces>"
        << "<AllowMulticast>" << (multicast ? "spdp" : "false") << "</AllowMulticast>";
  }
  xml << "</General><Discovery>"
      << "<ParticipantIndex>auto</ParticipantIndex>"
      << "<MaxAutoParticipantIndex>" << config.max_participants_per_host - 1
      << "</MaxAutoParticipantIndex><Peers>";
  if (!bound.empty()) xml << "<Peer address=\"" << bound << "\"/>";
  for (const std::string& peer : config.unicast_peers) xml << "<Peer address=\"" << peer << "\"/>";
  xml << "</Peers></Discovery>"
      << "<SharedMemory><Enable>false</Enable></SharedMemory>";
  if (config.socket_receive_buffer_bytes > 0) {
    xml << "<Internal><SocketReceiveBufferSize max=\"" << config.socket_receive_buffer_bytes
        << "B\"/></Internal>";
  }
  xml << "</Domain></CycloneDDS>";
  return xml.str();
}

QosPtr MakeParticipantQos(const ParticipantConfig& config) {
  QosPtr qos(dds_create_qos());
  if (config.security_folder.empty()) return qos;
  const SecurityFiles files = SecurityFilesIn(config.security_folder);
  const auto add = [&qos](const std::string& name, const std::string& value) {
    dds_qset_prop(qos.get(), name.c_str(), value.c_str());
  };
  // Each plugin: its library (Debian installs them outside the linker's search path) and its
  // entry points, then its documents as file: URIs.
  const auto plugin = [&add](const std::string& kind, const std::string& library,
                             const std::string& entry) {
    add("dds.sec." + kind + ".library.path", kCyclonePluginDir + library);
    add("dds.sec." + kind + ".library.init", "init_" + entry);
    add("dds.sec." + kind + ".library.finalize", "finalize_" + entry);
  };
  plugin("auth", "libdds_security_auth.so", "authentication");
  add("dds.sec.auth.identity_ca", "file:" + files.identity_ca);
  add("dds.sec.auth.identity_certificate", "file:" + files.certificate);
  add("dds.sec.auth.private_key", "file:" + files.private_key);
  if (!files.identity_crl.empty()) {  // Cyclone's own name for the PKI-DH revocation list
    add("org.eclipse.cyclonedds.sec.auth.crl", "file:" + files.identity_crl);
  }
  plugin("access", "libdds_security_ac.so", "access_control");
  add("dds.sec.access.permissions_ca", "file:" + files.permissions_ca);
  add("dds.sec.access.governance", "file:" + files.governance);
  add("dds.sec.access.permissions", "file:" + files.permissions);
  plugin("crypto", "libdds_security_crypto.so", "crypto");
  return qos;
}

QosPtr MakeEndpointQos(const contract::TopicQos& qos) {
  QosPtr out(dds_create_qos());
  dds_qset_reliability(out.get(),
                       qos.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(
      out.get(), qos.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  if (qos.history_depth == 0) {
    dds_qset_history(out.get(), DDS_HISTORY_KEEP_ALL, 0);
  } else {
    dds_qset_history(out.get(), DDS_HISTORY_KEEP_LAST, qos.history_depth);
  }
  if (qos.deadline) dds_qset_deadline(out.get(), qos.deadline->count());
  if (qos.liveliness_lease) {
    dds_qset_liveliness(out.get(),
                        qos.liveliness_kind == contract::LivelinessKind::kManualByTopic
                            ? DDS_LIVELINESS_MANUAL_BY_TOPIC
                            : DDS_LIVELINESS_AUTOMATIC,
                        qos.liveliness_lease->count());
  }
  return out;
}

}  // namespace imp::transport::cyclone_backend
