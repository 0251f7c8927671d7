// SerializeCdr / DeserializeCdr, implemented once with fastcdr and the fastddsgen classes. For
// @final XCDR1 types this is the byte stream both Fast DDS and Cyclone DDS put on the wire.

#include "imp/transport/cdr.h"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <string>
#include <type_traits>

#include "../src/common.h"
#include "convert.h"

namespace imp::transport {
namespace {

constexpr std::size_t kEncapsulationSize = 4;

/// Throws if an enum member holds a value outside its enum (fastcdr reads any 32-bit number).
template <class T>
void CheckEnums(const T& value, const std::string& type) {
  msg::ForEachField<T>([&](const auto& field) {
    using M = typename std::decay_t<decltype(field)>::Type;
    if constexpr (std::is_enum_v<M>) {
      const M v = value.*field.member;
      if (!msg::IsValid(v)) {
        throw TransportError("malformed CDR payload of " + type + ": " + field.name + " = " +
                             std::to_string(static_cast<std::uint32_t>(v)) + " is not a " +
                             msg::EnumTraits<M>::kTypeName);
      }
    }
  });
}

}  // namespace

template <class T>
std::vector<std::uint8_t> SerializeCdr(const T& value) {
  typename fastdds_backend::DdsTypes<T>::Data dds;
  fastdds_backend::ToDds(value, dds);
  const std::size_t body = dds.getCdrSerializedSize(dds);
  const std::size_t padding = (4 - body % 4) % 4;
  std::vector<std::uint8_t> out(kEncapsulationSize + body + padding, 0);
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(out.data()), out.size());
  eprosima::fastcdr::Cdr ser(buffer, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    ser.serialize_encapsulation();
    dds.serialize(ser);
  } catch (const eprosima::fastcdr::exception::Exception& e) {
    throw TransportError(std::string("CDR serialisation of ") + msg::MessageTraits<T>::kTypeName +
                         " failed: " + e.what());
  }
  if (ser.getSerializedDataLength() != kEncapsulationSize + body) {
    throw TransportError(std::string("CDR serialisation of ") + msg::MessageTraits<T>::kTypeName +
                         " produced an unexpected length");
  }
  out[3] = static_cast<std::uint8_t>(padding);  // XTypes 1.3, 7.6.3.1.2: options = padding
  return out;
}

template <class T>
T DeserializeCdr(const std::uint8_t* data, std::size_t size) {
  const std::string type = msg::MessageTraits<T>::kTypeName;
  if (data == nullptr || size < kEncapsulationSize) {
    throw TransportError("CDR payload of " + type + " too short: " + std::to_string(size) +
                         " bytes");
  }
  if (data[0] != 0x00 || (data[1] != 0x00 && data[1] != 0x01)) {
    throw TransportError("CDR payload of " + type +
                         " has an unsupported encapsulation (expected CDR_BE or CDR_LE)");
  }
  typename fastdds_backend::DdsTypes<T>::Data dds;
  // fastcdr never writes through a deserialising buffer; the cast only satisfies its interface.
  eprosima::fastcdr::FastBuffer buffer(const_cast<char*>(reinterpret_cast<const char*>(data)),
                                       size);
  eprosima::fastcdr::Cdr deser(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    deser.read_encapsulation();
    dds.deserialize(deser);
  } catch (const eprosima::fastcdr::exception::Exception& e) {
    throw TransportError("malformed CDR payload of " + type + " (" + std::to_string(size) +
                         " bytes): " + e.what());
  } catch (const std::exception& e) {
    throw TransportError("malformed CDR payload of " + type + ": " + e.what());
  }
  // A bounded string longer than its bound is truncated by fastcdr; it then re-encodes shorter
  // than it was read. More than 3 trailing bytes (beyond alignment padding) is not CDR of T.
  const std::size_t consumed = deser.getSerializedDataLength();
  if (consumed != kEncapsulationSize + dds.getCdrSerializedSize(dds)) {
    throw TransportError("malformed CDR payload of " + type + ": a string exceeds its bound");
  }
  if (size - consumed > 3) {
    throw TransportError("malformed CDR payload of " + type + ": " +
                         std::to_string(size - consumed) + " trailing bytes");
  }
  T value;
  try {
    fastdds_backend::FromDds(dds, value);
  } catch (const std::exception& e) {
    throw TransportError("malformed CDR payload of " + type + ": " + e.what());
  }
  CheckEnums(value, type);
  return value;
}

#define IMP_CDR_INSTANTIATE(Type)                                                     \
  template std::vector<std::uint8_t> SerializeCdr<msg::Type>(const msg::Type& value); \
  template msg::Type DeserializeCdr<msg::Type>(const std::uint8_t* data, std::size_t size);

IMP_MSG_FOR_EACH_MESSAGE(IMP_CDR_INSTANTIATE)

#undef IMP_CDR_INSTANTIATE

}  // namespace imp::transport
