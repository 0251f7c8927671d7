#pragma once

// Translation of ParticipantConfig into a Cyclone DDS 0.10 XML configuration and of TopicQos
// into a dds_qos_t.

#include <dds/dds.h>

#include <memory>
#include <string>

#include "imp/transport/transport.h"

namespace imp::transport::cyclone_backend {

/// On loopback: interface 127.0.0.1, no multicast, unicast peers at 127.0.0.1 (all participant
/// indices up to MaxAutoParticipantIndex), automatic participant index, no shared memory. With
/// an interface address: that interface only, AllowMulticast false (or spdp), the address and
/// unicast_peers as Peers.
std::string MakeDomainXml(const ParticipantConfig& config);

/// Owning pointer to a dds_qos_t.
struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

/// The participant's QoS: with a security folder, the DDS Security properties that load
/// Cyclone's builtin plugins (from Debian's plugin directory) with the identity's files.
QosPtr MakeParticipantQos(const ParticipantConfig& config);

/// Same QoS for writers and readers (Cyclone uses one QoS type for both).
QosPtr MakeEndpointQos(const contract::TopicQos& qos);

}  // namespace imp::transport::cyclone_backend
