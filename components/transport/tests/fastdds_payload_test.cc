// The payload Fast DDS writers send is padded to a multiple of 4 bytes with the padding in the
// encapsulation options, and equals SerializeCdr (hence Cyclone's bytes, cdr_test): Fast DDS
// 2.9.1 verifies a signed payload (governance data_protection_kind SIGN) of no other length
// (docs/security.md, "Signed payloads on Fast DDS 2.9"). No DDS entity.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "fastdds/convert.h"
#include "imp/transport/cdr.h"

namespace imp::transport::testing {
namespace {

/// The serialized payload of the transport's Fast DDS TopicDataType for `value`.
template <class T>
std::vector<std::uint8_t> FastDdsBytes(const T& value) {
  typename fastdds_backend::DdsTypes<T>::Data dds;
  fastdds_backend::ToDds(value, dds);
  typename fastdds_backend::DdsTypes<T>::PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  if (!type.serialize(&dds, &payload)) return {};
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

TEST(FastDdsPayload, DiagnosticsOfEveryStringLengthIsPaddedAsSerializeCdr) {
  for (std::size_t n = 0; n < 8; ++n) {  // the payload's length modulo 4 takes every value
    SCOPED_TRACE(n);
    msg::Diagnostics d;
    d.component = "joint_io";
    d.command_writers = std::string(n, 'g');
    const std::vector<std::uint8_t> bytes = FastDdsBytes(d);
    ASSERT_GE(bytes.size(), 4u);
    EXPECT_EQ(bytes.size() % 4, 0u);
    EXPECT_EQ(bytes, SerializeCdr(d));
    EXPECT_EQ(DeserializeCdr<msg::Diagnostics>(bytes.data(), bytes.size()).command_writers,
              d.command_writers);
  }
}

TEST(FastDdsPayload, PlantJointsEndingWithABooleanIsPadded) {
  msg::PlantJoints p;
  p.has_velocity = true;
  const std::vector<std::uint8_t> bytes = FastDdsBytes(p);
  ASSERT_GE(bytes.size(), 4u);
  EXPECT_EQ(bytes.size() % 4, 0u);
  EXPECT_EQ(bytes[3], 3u);  // body 4k + 1 bytes: 3 of padding
  EXPECT_EQ(bytes, SerializeCdr(p));
}

}  // namespace
}  // namespace imp::transport::testing
