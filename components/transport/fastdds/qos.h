#pragma once

// Translation of ParticipantConfig and TopicQos into Fast DDS 2.9 QoS objects.

#include <chrono>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "imp/transport/transport.h"

namespace imp::transport::fastdds_backend {

/// UDPv4 only (no shared memory, no data sharing: cross-vendor traffic needs UDP); on loopback:
/// 127.0.0.1 whitelist, no multicast, unicast initial peers at the well-known discovery ports of
/// the first participant indices. With an interface address: the same, on that address (plus
/// multicast SPDP on 239.255.0.1 if allowed), with unicast_peers as further initial peers.
eprosima::fastdds::dds::DomainParticipantQos MakeParticipantQos(const ParticipantConfig& config,
                                                                int participant_id);

/// Endpoint QoS; throws TransportError for a deadline below 2 ms (Fast DDS cannot time it).
eprosima::fastdds::dds::DataWriterQos MakeWriterQos(const contract::TopicQos& qos);
eprosima::fastdds::dds::DataReaderQos MakeReaderQos(const contract::TopicQos& qos);

/// The period a Fast DDS reader requests for a deadline, so that its timer, which Fast DDS 2.9
/// rounds down to whole milliseconds, fires no earlier than `deadline` (5 ms -> 5.999 ms).
std::chrono::nanoseconds ReaderTimerPeriod(std::chrono::nanoseconds deadline);

}  // namespace imp::transport::fastdds_backend
