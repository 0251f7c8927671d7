// Every sample names its writer: a reader created with an origin callback tells two writers'
// samples apart by GUID, and its status lists the GUIDs of the writers it matched (joint_io
// reports a second JointCommand writer by them), for every vendor pair.

#include <gtest/gtest.h>

#include <optional>
#include <utility>

#include "test_support.h"

namespace imp::transport::testing {
namespace {

constexpr int kDomainBase = 136;  // 136..139

contract::TopicQos ReliableQos() {
  contract::TopicQos qos;
  qos.reliable = true;
  qos.history_depth = 16;
  return qos;
}

msg::JointCommand CommandFrom(const std::string& source, std::uint64_t seq) {
  msg::JointCommand c;
  c.header.source = source;
  c.header.seq = seq;
  c.answered_seq = seq;
  return c;
}

bool Listed(const ReaderStatus& s, const Guid& guid) {
  for (int i = 0; i < s.listed_writers; ++i) {
    if (s.writers[i].guid == guid) return true;
  }
  return false;
}

class OriginTest : public ::testing::TestWithParam<VendorPair> {};

TEST_P(OriginTest, SamplesCarryTheirWritersGuidAndTheStatusListsThem) {
  const VendorPair pair = GetParam();
  const int domain = kDomainBase + pair.domain_offset;
  auto sub = CreateParticipant(Config(pair.reader, domain, "origin_sub"));
  auto pub_a = CreateParticipant(Config(pair.writer, domain, "origin_a"));
  auto pub_b = CreateParticipant(Config(pair.writer, domain, "origin_b"));

  Collector<std::pair<std::string, Guid>> received;
  auto reader = sub->CreateReaderWithOrigin<msg::JointCommand>(
      "imp/test/origin", ReliableQos(), [&](const msg::JointCommand& c, const SampleOrigin& o) {
        received.Add({c.header.source, o.writer});
      });
  auto writer_a = pub_a->CreateWriter<msg::JointCommand>("imp/test/origin", ReliableQos());
  std::optional<Writer<msg::JointCommand>> writer_b(
      pub_b->CreateWriter<msg::JointCommand>("imp/test/origin", ReliableQos()));
  ASSERT_TRUE(reader.WaitForMatch(2, kWait));
  ASSERT_TRUE(writer_a.WaitForMatch(1, kWait));
  ASSERT_TRUE(writer_b->WaitForMatch(1, kWait));
  // Discovery may list a writer a little after the match count: wait for both entries.
  ASSERT_TRUE(reader.WaitFor([](const ReaderStatus& s) { return s.listed_writers == 2; }, kWait))
      << "listed " << reader.Status().listed_writers;

  for (std::uint64_t i = 1; i <= 3; ++i) {
    writer_a.Write(CommandFrom("a", i));
    writer_b->Write(CommandFrom("b", i));
  }
  const auto got = received.WaitFor(6);
  ASSERT_EQ(got.size(), 6u);
  std::optional<Guid> guid_a, guid_b;
  for (const auto& [source, guid] : got) {
    std::optional<Guid>& mine = source == "a" ? guid_a : guid_b;
    if (!mine) mine = guid;
    EXPECT_EQ(ToString(guid), ToString(*mine)) << "one writer, one GUID";
  }
  ASSERT_TRUE(guid_a && guid_b);
  EXPECT_NE(ToString(*guid_a), ToString(*guid_b));
  EXPECT_NE(ToString(*guid_a), ToString(Guid{})) << "a zero GUID names no writer";
  const ReaderStatus status = reader.Status();
  EXPECT_TRUE(Listed(status, *guid_a)) << ToString(*guid_a);
  EXPECT_TRUE(Listed(status, *guid_b)) << ToString(*guid_b);

  // Unmatched: taken off the list. The participant goes too: Fast DDS 2.9 does not unmatch a
  // deleted Cyclone writer whose participant lives on (seen), only a participant that left.
  writer_b.reset();
  pub_b.reset();
  ASSERT_TRUE(reader.WaitFor([](const ReaderStatus& s) { return s.listed_writers == 1; }, kWait))
      << "matched " << reader.Status().matched_writers << " listed "
      << reader.Status().listed_writers << " first " << ToString(reader.Status().writers[0].guid)
      << " second " << ToString(reader.Status().writers[1].guid) << " b " << ToString(*guid_b);
  EXPECT_TRUE(Listed(reader.Status(), *guid_a));
}

TEST(GuidText, GroupsOfFourBytesInHex) {
  Guid g;
  for (std::size_t i = 0; i < g.bytes.size(); ++i) g.bytes[i] = static_cast<std::uint8_t>(i * 17);
  EXPECT_EQ(ToString(g), "00112233.44556677.8899aabb.ccddeeff");
}

INSTANTIATE_TEST_SUITE_P(AllVendorPairs, OriginTest, ::testing::ValuesIn(AllPairs()), PairName);

}  // namespace
}  // namespace imp::transport::testing
