// SerializeCdr / DeserializeCdr: byte equality with what Cyclone DDS puts on the wire (a sample
// written by a Cyclone writer, taken as serialised data by a Cyclone reader), round trips for
// every message type, and clear errors on malformed input.

#include "imp/transport/cdr.h"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "cyclone/convert.h"
#include "imp/contract/idl_text.h"
#include "test_support.h"

namespace imp::transport::testing {
namespace {

constexpr int kCycloneDomain = 160;  // this suite's range: 160..179 (recorder tests)

/// A Cyclone participant on kCycloneDomain, deleted with everything it owns.
class CycloneDomain {
 public:
  CycloneDomain() : participant_(dds_create_participant(kCycloneDomain, nullptr, nullptr)) {}
  ~CycloneDomain() {
    if (participant_ > 0) dds_delete(participant_);
  }
  dds_entity_t participant() const { return participant_; }

 private:
  dds_entity_t participant_;
};

/// Writes `value` with a Cyclone writer and returns the serialised sample a Cyclone reader of the
/// same topic holds: the exact payload Cyclone sends on the wire.
template <class T>
std::vector<std::uint8_t> CycloneBytes(dds_entity_t participant, const T& value,
                                       const std::string& topic_name) {
  using C = cyclone_backend::CTypes<T>;
  dds_entity_t topic =
      dds_create_topic(participant, C::Descriptor(), topic_name.c_str(), nullptr, nullptr);
  EXPECT_GT(topic, 0) << dds_strretcode(topic);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_entity_t reader = dds_create_reader(participant, topic, qos, nullptr);
  dds_entity_t writer = dds_create_writer(participant, topic, qos, nullptr);
  dds_delete_qos(qos);
  EXPECT_GT(reader, 0);
  EXPECT_GT(writer, 0);

  // Wait (bounded) until the writer has matched the reader, then until data is available.
  dds_entity_t waitset = dds_create_waitset(participant);
  dds_set_status_mask(writer, DDS_PUBLICATION_MATCHED_STATUS);
  dds_waitset_attach(waitset, writer, writer);
  dds_publication_matched_status_t matched{};
  for (int i = 0; i < 100 && matched.current_count < 1; ++i) {
    dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(100));
    dds_get_publication_matched_status(writer, &matched);
  }
  EXPECT_GE(matched.current_count, 1u) << "Cyclone writer never matched its reader";
  dds_waitset_detach(waitset, writer);

  typename C::Data sample;
  std::memset(&sample, 0, sizeof sample);
  cyclone_backend::ToC(value, sample);
  EXPECT_EQ(dds_write(writer, &sample), DDS_RETCODE_OK);

  dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);
  dds_waitset_attach(waitset, condition, condition);
  EXPECT_GT(dds_waitset_wait(waitset, nullptr, 0, DDS_SECS(15)), 0) << "no sample arrived";
  ddsi_serdata* serdata = nullptr;
  dds_sample_info_t info;
  std::vector<std::uint8_t> bytes;
  if (dds_takecdr(reader, &serdata, 1, &info, DDS_ANY_STATE) == 1) {
    bytes.resize(ddsi_serdata_size(serdata));
    ddsi_serdata_to_ser(serdata, 0, bytes.size(), bytes.data());
    ddsi_serdata_unref(serdata);
  }
  dds_delete(waitset);
  dds_delete(reader);
  dds_delete(writer);
  dds_delete(topic);
  return bytes;
}

std::string Hex(const std::vector<std::uint8_t>& bytes) {
  static const char* kDigits = "0123456789abcdef";
  std::string out;
  for (std::uint8_t b : bytes) {
    out += kDigits[b >> 4];
    out += kDigits[b & 15];
    out += ' ';
  }
  return out;
}

/// For several samples of T: SerializeCdr equals Cyclone's bytes, and both deserialise to a
/// value that serialises to the same bytes again.
template <class T>
void CheckType(dds_entity_t participant) {
  const std::string name = msg::MessageTraits<T>::kTypeName;
  SCOPED_TRACE(name);
  for (int i : {0, 1, 5, 13, 32}) {  // string lengths vary, and so does the padding
    const T value = MakeSample<T>(i);
    const std::vector<std::uint8_t> ours = SerializeCdr(value);
    const std::vector<std::uint8_t> cyclone =
        CycloneBytes(participant, value, "imp_test_cdr_" + std::to_string(i));
    ASSERT_FALSE(cyclone.empty());
    EXPECT_EQ(Hex(ours), Hex(cyclone)) << "sample " << i;
    const T back = DeserializeCdr<T>(cyclone.data(), cyclone.size());
    ExpectSame(back, value);
    EXPECT_EQ(Hex(SerializeCdr(back)), Hex(ours)) << "sample " << i;
  }
}

TEST(CdrTest, BytesEqualCycloneWireForEveryType) {
  CycloneDomain domain;
  ASSERT_GT(domain.participant(), 0);
  for (msg::MessageType type : msg::kAllMessageTypes) {
    msg::VisitMessageType(
        type, [&](auto tag) { CheckType<typename decltype(tag)::type>(domain.participant()); });
  }
}

template <class T>
void ExpectRoundTrip(const T& value) {
  const std::vector<std::uint8_t> bytes = SerializeCdr(value);
  ASSERT_GE(bytes.size(), 4u);
  EXPECT_EQ(bytes[0], 0x00);
  EXPECT_EQ(bytes[1], 0x01);  // CDR_LE
  EXPECT_EQ(bytes.size() % 4, 0u);
  ExpectSame(DeserializeCdr<T>(bytes.data(), bytes.size()), value);
}

TEST(CdrTest, RoundTripEveryType) {
  for (int i : {0, 3, 32}) {
    for (msg::MessageType type : msg::kAllMessageTypes) {
      msg::VisitMessageType(type, [&](auto tag) {
        using T = typename decltype(tag)::type;
        SCOPED_TRACE(msg::MessageTraits<T>::kTypeName);
        ExpectRoundTrip(MakeSample<T>(i));
      });
    }
  }
}

// The sample factory sets every member of every type: a member added to the IDL is exercised by
// every test that uses MakeSample, with no edit of the tests.
TEST(CdrTest, SampleFactorySetsEveryMember) {
  for (msg::MessageType type : msg::kAllMessageTypes) {
    msg::VisitMessageType(type, [&](auto tag) {
      using T = typename decltype(tag)::type;
      msg::ForEachField<T>([&](const auto& field) {
        bool set = false;  // a bool is false in every other sample, a string empty in some
        for (int i : {3, 4}) {
          const T sample = MakeSample<T>(i);
          T cleared = sample;
          cleared.*field.member = typename std::decay_t<decltype(field)>::Type{};
          set = set || SerializeCdr(cleared) != SerializeCdr(sample);
        }
        EXPECT_TRUE(set) << msg::MessageTraits<T>::kTypeName << "." << field.name
                         << " is left at its default";
      });
    });
  }
}

// A Fast DDS writer puts any 32-bit number into an enum member; the recorded payload is then not
// a valid sample, and reading it says which member and value.
TEST(CdrTest, EnumValueOutsideItsEnumThrowsTransportError) {
  msg::Diagnostics d = MakeSample<msg::Diagnostics>(2);
  d.mode = static_cast<msg::Mode>(9);
  const std::vector<std::uint8_t> bytes = SerializeCdr(d);
  try {
    DeserializeCdr<msg::Diagnostics>(bytes.data(), bytes.size());
    FAIL() << "mode 9 was accepted";
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("mode = 9 is not a imp_msgs::Mode"), std::string::npos)
        << e.what();
  }
  d.mode = msg::Mode::kFault;
  const std::vector<std::uint8_t> good = SerializeCdr(d);
  EXPECT_EQ(DeserializeCdr<msg::Diagnostics>(good.data(), good.size()).mode, msg::Mode::kFault);
}

TEST(CdrTest, MalformedInputThrowsTransportError) {
  const std::vector<std::uint8_t> good = SerializeCdr(MakeSample<msg::Diagnostics>(7));
  // Every truncation of a valid payload fails cleanly (beyond the alignment padding).
  for (std::size_t n = 0; n + 4 <= good.size(); ++n) {
    EXPECT_THROW(DeserializeCdr<msg::Diagnostics>(good.data(), n), TransportError) << n << " bytes";
  }
  std::vector<std::uint8_t> bad_header = good;
  bad_header[0] = 0x7f;
  EXPECT_THROW(DeserializeCdr<msg::Diagnostics>(bad_header.data(), bad_header.size()),
               TransportError);
  // header.source claims 4 GiB.
  std::vector<std::uint8_t> huge = SerializeCdr(MakeSample<msg::JointState>(3));
  huge[4 + 16] = huge[4 + 17] = huge[4 + 18] = huge[4 + 19] = 0xff;
  EXPECT_THROW(DeserializeCdr<msg::JointState>(huge.data(), huge.size()), TransportError);
  // header.source longer than string<32>.
  msg::Header h = MakeSample<msg::Header>(1);
  msg::JointState long_source;
  long_source.header = h;
  std::vector<std::uint8_t> longer = SerializeCdr(long_source);
  std::vector<std::uint8_t> crafted(longer.begin(), longer.begin() + 4 + 16);
  const std::string name(40, 'x');
  const std::uint32_t len = static_cast<std::uint32_t>(name.size() + 1);
  for (int i = 0; i < 4; ++i) crafted.push_back(static_cast<std::uint8_t>(len >> (8 * i)));
  crafted.insert(crafted.end(), name.begin(), name.end());
  crafted.push_back(0);
  crafted.resize(crafted.size() + 128, 0);  // room for the remaining fields
  EXPECT_THROW(DeserializeCdr<msg::JointState>(crafted.data(), crafted.size()), TransportError);
  EXPECT_THROW(DeserializeCdr<msg::JointState>(nullptr, 0), TransportError);
}

TEST(CdrTest, TypeNamesAndIdl) {
  for (msg::MessageType type : msg::kAllMessageTypes) {
    const auto back = msg::MessageTypeFromName(msg::TypeName(type));
    ASSERT_TRUE(back.has_value()) << msg::TypeName(type);
    EXPECT_EQ(*back, type);
    // Every type is declared in the embedded IDL.
    const std::string_view name = msg::TypeName(type).substr(std::string_view("imp_msgs::").size());
    EXPECT_NE(contract::ImpedanceIdl().find("struct " + std::string(name) + " {"),
              std::string_view::npos)
        << name;
  }
  EXPECT_EQ(msg::TypeName(msg::MessageType::kControllerState), "imp_msgs::ControllerState");
  EXPECT_FALSE(msg::MessageTypeFromName("imp_msgs::Nope").has_value());
  EXPECT_NE(contract::ImpedanceIdl().find("module imp_msgs"), std::string_view::npos);
}

}  // namespace
}  // namespace imp::transport::testing
