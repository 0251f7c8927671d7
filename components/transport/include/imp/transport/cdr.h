#pragma once

// Vendor-neutral CDR serialisation of the messages of messages.h: the exact payload bytes a DDS
// writer of either vendor puts on the wire (encapsulated XCDR1, little endian; every type is
// @final). Used to record samples (MCAP "cdr" message encoding) and to replay them.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "imp/contract/messages.h"
#include "imp/transport/transport.h"

namespace imp::transport {

/// Serialises `value` as encapsulated XCDR1 little endian (4-byte encapsulation header
/// 00 01 00 pp, payload padded to a multiple of 4 with pp = number of padding bytes, as Cyclone
/// DDS writes it). Throws TransportError if a string exceeds its IDL bound.
template <class T>
std::vector<std::uint8_t> SerializeCdr(const T& value);

/// Parses encapsulated CDR (XCDR1, either endianness) of `size` bytes at `data` into a T.
/// Throws TransportError on a bad encapsulation header, short input, over-long strings or any
/// other malformed content; never reads outside [data, data + size).
template <class T>
T DeserializeCdr(const std::uint8_t* data, std::size_t size);

/// IDL type name of `type`, e.g. "imp_msgs::JointState" (MessageTraits<T>::kTypeName).
std::string_view TypeName(msg::MessageType type);

/// The MessageType whose IDL type name is `name` ("imp_msgs::JointState"); nullopt if none.
std::optional<msg::MessageType> MessageTypeFromName(std::string_view name);

/// Every MessageType, in declaration order.
const std::vector<msg::MessageType>& AllMessageTypes();

/// The full text of idl/impedance.idl, embedded at build time (MCAP "omgidl" schema data).
std::string_view ImpedanceIdl();

}  // namespace imp::transport
