#pragma once

// Helpers shared by both backends: string bounds, RTPS port mapping, configuration checks.

#include <chrono>
#include <string>

#include "imp/transport/transport.h"
#include "imp/transport/visit.h"

namespace imp::transport::detail {

/// Throws TransportError if `value` is longer than `max_length` characters.
void CheckLength(const std::string& value, std::size_t max_length, const char* field);

/// Throws TransportError if the configuration cannot be honoured (domain id, peers, ...).
void ValidateConfig(const ParticipantConfig& config);

/// Throws TransportError if the QoS is meaningless (negative depth, non-positive periods).
void ValidateQos(const contract::TopicQos& qos, const std::string& topic);

/// An IPv4 address and UDP port, parsed from "ADDRESS:PORT".
struct UdpEndpoint {
  std::string address;
  int port = 0;
};

/// Parses a discovery server "IPv4:PORT" (port 1..65535); throws TransportError naming it.
UdpEndpoint ParseDiscoveryServer(const std::string& text);

/// RTPS well-known metatraffic unicast port of participant `index` in `domain_id` (spec 9.6.1.1).
int DiscoveryUnicastPort(int domain_id, int index);

}  // namespace imp::transport::detail

namespace imp::transport::detail {

using transport::TypeTag;
using transport::VisitMessageType;

}  // namespace imp::transport::detail
