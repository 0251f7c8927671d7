#pragma once

// Vendor-neutral CDR serialisation of the messages of imp/contract/messages.h: the exact payload
// bytes a DDS writer of either vendor puts on the wire (encapsulated XCDR1, little endian; every
// type is @final). Used to record samples (MCAP "cdr" message encoding) and to replay them. The
// type names and the IDL text are in the contract (msg::TypeName, contract::ImpedanceIdl).

#include <cstddef>
#include <cstdint>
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

}  // namespace imp::transport
