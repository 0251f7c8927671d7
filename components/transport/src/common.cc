// Checks and constants shared by the Fast DDS and Cyclone DDS backends.

#include "common.h"

#include <arpa/inet.h>

#include <cstdlib>

namespace imp::transport::detail {
namespace {

constexpr int kPortBase = 7400;         // PB
constexpr int kDomainGain = 250;        // DG
constexpr int kParticipantGain = 2;     // PG
constexpr int kUnicastMetaOffset = 10;  // d1
constexpr int kMaxDomainId = 230;       // keeps every port below 65536

}  // namespace

void CheckLength(const std::string& value, std::size_t max_length, const char* field) {
  if (value.size() > max_length) {
    throw TransportError(std::string("field '") + field + "' is " + std::to_string(value.size()) +
                         " characters long, the IDL bound is " + std::to_string(max_length));
  }
}

void ValidateConfig(const ParticipantConfig& config) {
  if (config.domain_id < 0 || config.domain_id > kMaxDomainId) {
    throw TransportError("DDS domain id " + std::to_string(config.domain_id) + " out of range 0.." +
                         std::to_string(kMaxDomainId));
  }
  if (config.max_participants_per_host < 1 || config.max_participants_per_host > 100) {
    throw TransportError("max_participants_per_host must be in 1..100");
  }
  if (!config.interface_address.empty()) {
    in_addr addr{};
    if (inet_pton(AF_INET, config.interface_address.c_str(), &addr) != 1) {
      throw TransportError("interface address '" + config.interface_address +
                           "' is not an IPv4 address");
    }
    if (config.loopback_only) {
      throw TransportError("interface address '" + config.interface_address +
                           "' given but the participant is loopback_only");
    }
  }
  for (const std::string& peer : config.unicast_peers) {
    in_addr addr{};
    if (inet_pton(AF_INET, peer.c_str(), &addr) != 1) {
      throw TransportError("unicast peer '" + peer + "' is not an IPv4 address");
    }
    if (config.loopback_only && (ntohl(addr.s_addr) >> 24) != 127) {
      throw TransportError("unicast peer '" + peer + "' is not a loopback address but the " +
                           "participant is loopback_only");
    }
  }
  for (const std::string& server : config.discovery_servers) ParseDiscoveryServer(server);
  if (!config.discovery_servers.empty() && !config.loopback_only &&
      config.interface_address.empty()) {
    throw TransportError("discovery servers need an interface address (or loopback_only)");
  }
  if (!config.discovery_servers.empty() && config.allow_multicast) {
    throw TransportError("discovery servers and multicast discovery exclude each other");
  }
}

UdpEndpoint ParseDiscoveryServer(const std::string& text) {
  const auto colon = text.rfind(':');
  UdpEndpoint e;
  in_addr addr{};
  if (colon == std::string::npos || inet_pton(AF_INET, text.substr(0, colon).c_str(), &addr) != 1) {
    throw TransportError("discovery server '" + text + "': expected IPv4:PORT");
  }
  e.address = text.substr(0, colon);
  char* end = nullptr;
  const long port = std::strtol(text.c_str() + colon + 1, &end, 10);
  if (end == text.c_str() + colon + 1 || *end != '\0' || port < 1 || port > 65535) {
    throw TransportError("discovery server '" + text + "': port must be 1..65535");
  }
  e.port = static_cast<int>(port);
  return e;
}

void ValidateQos(const contract::TopicQos& qos, const std::string& topic) {
  if (qos.history_depth < 0) {
    throw TransportError("topic '" + topic + "': history_depth must be >= 0");
  }
  if (qos.deadline && qos.deadline->count() <= 0) {
    throw TransportError("topic '" + topic + "': deadline must be positive");
  }
  if (qos.liveliness_lease && qos.liveliness_lease->count() <= 0) {
    throw TransportError("topic '" + topic + "': liveliness lease must be positive");
  }
}

int DiscoveryUnicastPort(int domain_id, int index) {
  return kPortBase + kDomainGain * domain_id + kUnicastMetaOffset + kParticipantGain * index;
}

}  // namespace imp::transport::detail
