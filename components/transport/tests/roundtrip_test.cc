// Writer and reader on separate participants (same process) for every vendor pair: samples
// arrive complete, in order, and bit-exact.

#include <gtest/gtest.h>

#include <optional>
#include <thread>

#include "test_support.h"

namespace imp::transport::testing {
namespace {

constexpr int kJointStateDomainBase = 100;  // 100..103
constexpr int kAllTypesDomainBase = 104;    // 104..107 (and 108..111 for TakeLatest)
constexpr int kTransientDomainBase = 122;   // 122..125
constexpr int kEnumDomain = 130;
constexpr int kSamples = 50;

contract::TopicQos ReliableQos() {
  contract::TopicQos qos;
  qos.reliable = true;
  qos.history_depth = 64;  // deeper than the burst, so no sample is replaced before delivery
  return qos;
}

class RoundTripTest : public ::testing::TestWithParam<VendorPair> {};

TEST_P(RoundTripTest, FiftyReliableJointStatesArriveExactly) {
  const VendorPair pair = GetParam();
  const int domain = kJointStateDomainBase + pair.domain_offset;
  auto pub = CreateParticipant(Config(pair.writer, domain, "rt_pub"));
  auto sub = CreateParticipant(Config(pair.reader, domain, "rt_sub"));

  Collector<msg::JointState> received;
  Collector<msg::JointState> warmups;
  auto reader = sub->CreateReader<msg::JointState>(
      "imp/test/joint_state", ReliableQos(), [&](const msg::JointState& s) {
        (s.header.source == kWarmupSource ? warmups : received).Add(s);
      });
  auto writer = pub->CreateWriter<msg::JointState>("imp/test/joint_state", ReliableQos());
  ASSERT_TRUE(writer.WaitForMatch(1, kWait)) << "writer never matched a reader";
  ASSERT_TRUE(reader.WaitForMatch(1, kWait)) << "reader never matched a writer";
  ASSERT_TRUE(WarmUp(writer, warmups, MakeSample<msg::JointState>(0)))
      << "no warm-up sample arrived";

  for (int i = 0; i < kSamples; ++i) writer.Write(MakeSample<msg::JointState>(i));

  const std::vector<msg::JointState> got = received.WaitFor(kSamples);
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kSamples));
  for (int i = 0; i < kSamples; ++i) {
    SCOPED_TRACE("sample " + std::to_string(i));
    ExpectSame(got[static_cast<std::size_t>(i)], MakeSample<msg::JointState>(i));
  }
  EXPECT_EQ(reader.Status().samples_lost, 0u);
  EXPECT_EQ(writer.Status().incompatible_qos, 0u);
}

/// Sends one sample of type T from `pub` to `sub` and checks it field by field.
template <class T>
void ExpectOneRoundTrip(Participant& pub, Participant& sub, const T& sample,
                        const std::string& topic) {
  SCOPED_TRACE(topic);
  Collector<T> received;
  Collector<T> warmups;
  auto reader = sub.CreateReader<T>(topic, ReliableQos(), [&](const T& s) {
    (s.header.source == kWarmupSource ? warmups : received).Add(s);
  });
  auto writer = pub.CreateWriter<T>(topic, ReliableQos());
  ASSERT_TRUE(writer.WaitForMatch(1, kWait));
  ASSERT_TRUE(reader.WaitForMatch(1, kWait));
  ASSERT_TRUE(WarmUp(writer, warmups, sample));
  writer.Write(sample);
  const std::vector<T> got = received.WaitFor(1);
  ASSERT_EQ(got.size(), 1u);
  ExpectSame(got[0], sample);
}

TEST_P(RoundTripTest, EveryMessageTypeArrivesExactly) {
  const VendorPair pair = GetParam();
  const int domain = kAllTypesDomainBase + pair.domain_offset;
  auto pub = CreateParticipant(Config(pair.writer, domain, "types_pub"));
  auto sub = CreateParticipant(Config(pair.reader, domain, "types_sub"));

  int i = 0;
  for (msg::MessageType type : msg::kAllMessageTypes) {
    msg::VisitMessageType(type, [&](auto tag) {
      using T = typename decltype(tag)::type;
      ExpectOneRoundTrip(*pub, *sub, MakeSample<T>(32 - i), "imp/test/type_" + std::to_string(i));
      ++i;
    });
  }
}

TEST_P(RoundTripTest, TakeLatestReturnsNewestSample) {
  const VendorPair pair = GetParam();
  const int domain = kAllTypesDomainBase + 4 + pair.domain_offset;  // 108..111
  auto pub = CreateParticipant(Config(pair.writer, domain, "poll_pub"));
  auto sub = CreateParticipant(Config(pair.reader, domain, "poll_sub"));

  contract::TopicQos qos = ReliableQos();
  auto reader = sub->CreateReader<msg::Wrench>("imp/test/wrench", qos);
  auto writer = pub->CreateWriter<msg::Wrench>("imp/test/wrench", qos);
  ASSERT_TRUE(writer.WaitForMatch(1, kWait));
  ASSERT_TRUE(reader.WaitForMatch(1, kWait));
  EXPECT_FALSE(reader.TakeLatest().has_value());

  // Polls with a bounded wait until a sample with header.seq == seq is taken, which it returns.
  auto poll_until_seq = [&](std::uint64_t seq, std::chrono::nanoseconds timeout) {
    std::optional<msg::Wrench> latest;
    const auto give_up = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < give_up) {
      if (auto s = reader.TakeLatest()) latest = s;
      if (latest && latest->header.seq == seq) break;
      std::this_thread::yield();
    }
    return latest;
  };
  // Warm up (see WarmUp in test_support.h), then publish five samples and expect the newest.
  msg::Wrench probe = MakeSample<msg::Wrench>(100);
  probe.header.source = kWarmupSource;
  bool in_sync = false;
  for (int attempt = 0; attempt < 500 && !in_sync; ++attempt) {
    writer.Write(probe);
    in_sync = poll_until_seq(probe.header.seq, 20ms).has_value();
  }
  ASSERT_TRUE(in_sync) << "no warm-up sample arrived";

  for (int i = 0; i < 5; ++i) writer.Write(MakeSample<msg::Wrench>(i));
  const std::optional<msg::Wrench> latest =
      poll_until_seq(MakeSample<msg::Wrench>(4).header.seq, kWait);
  ASSERT_TRUE(latest.has_value());
  ExpectSame(*latest, MakeSample<msg::Wrench>(4));
}

TEST_P(RoundTripTest, TransientLocalDeliversEverySampleWithoutWarmUp) {
  const VendorPair pair = GetParam();
  const int domain = kTransientDomainBase + pair.domain_offset;
  auto pub = CreateParticipant(Config(pair.writer, domain, "tl_pub"));
  auto sub = CreateParticipant(Config(pair.reader, domain, "tl_sub"));

  // A transient-local reader asks for the writer's history, so nothing written after (or even
  // before) matching is skipped, whatever the vendor pair.
  contract::TopicQos qos = ReliableQos();
  qos.transient_local = true;
  Collector<msg::JointState> received;
  auto reader = sub->CreateReader<msg::JointState>(
      "imp/test/joint_state_tl", qos, [&](const msg::JointState& s) { received.Add(s); });
  auto writer = pub->CreateWriter<msg::JointState>("imp/test/joint_state_tl", qos);
  ASSERT_TRUE(writer.WaitForMatch(1, kWait));
  ASSERT_TRUE(reader.WaitForMatch(1, kWait));

  for (int i = 0; i < kSamples; ++i) writer.Write(MakeSample<msg::JointState>(i));

  const std::vector<msg::JointState> got = received.WaitFor(kSamples);
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kSamples));
  for (int i = 0; i < kSamples; ++i) {
    SCOPED_TRACE("sample " + std::to_string(i));
    ExpectSame(got[static_cast<std::size_t>(i)], MakeSample<msg::JointState>(i));
  }
}

INSTANTIATE_TEST_SUITE_P(VendorPairs, RoundTripTest, ::testing::ValuesIn(AllPairs()), PairName);

// An enum member holding a value outside its enum (docs/messages.md, "Enums"): a Fast DDS writer
// sends it, a Cyclone reader drops it on receipt, a Fast DDS reader delivers it (the process's
// input check refuses it), and a Cyclone writer refuses to write it.
TEST(EnumOnTheWire, AValueOutsideTheEnumIsDroppedByCycloneAndDeliveredByFastDds) {
  constexpr int kDomain = kEnumDomain;
  auto pub = CreateParticipant(Config(Vendor::kFastDds, kDomain, "enum_pub"));
  auto fast = CreateParticipant(Config(Vendor::kFastDds, kDomain, "enum_fast"));
  auto cyclone = CreateParticipant(Config(Vendor::kCyclone, kDomain, "enum_cyclone"));
  Collector<msg::Diagnostics> to_fast, to_cyclone, warm_fast, warm_cyclone;
  const auto reader = [&](Participant& p, Collector<msg::Diagnostics>& into,
                          Collector<msg::Diagnostics>& warmups) {
    return p.CreateReader<msg::Diagnostics>(
        "imp/test/enum", ReliableQos(), [&into, &warmups](const msg::Diagnostics& d) {
          (d.header.source == kWarmupSource ? warmups : into).Add(d);
        });
  };
  auto fast_reader = reader(*fast, to_fast, warm_fast);
  auto cyclone_reader = reader(*cyclone, to_cyclone, warm_cyclone);
  auto writer = pub->CreateWriter<msg::Diagnostics>("imp/test/enum", ReliableQos());
  ASSERT_TRUE(writer.WaitForMatch(2, kWait));
  ASSERT_TRUE(fast_reader.WaitForMatch(1, kWait));
  ASSERT_TRUE(cyclone_reader.WaitForMatch(1, kWait));
  msg::Diagnostics probe = MakeSample<msg::Diagnostics>(0);
  probe.header.source = kWarmupSource;
  ASSERT_TRUE(WarmUp(writer, warm_fast, probe)) << "the Fast DDS reader never saw the warm-up";
  ASSERT_TRUE(WarmUp(writer, warm_cyclone, probe)) << "the Cyclone reader never saw the warm-up";

  msg::Diagnostics bad = MakeSample<msg::Diagnostics>(1);
  bad.header.source = "rogue";
  bad.mode = static_cast<msg::Mode>(9);
  msg::Diagnostics marker = MakeSample<msg::Diagnostics>(2);
  marker.header.source = "marker";
  marker.mode = msg::Mode::kFault;
  writer.Write(bad);
  writer.Write(marker);  // reliable and ordered: `bad` is delivered before it, or never

  const auto at_fast = to_fast.WaitFor(2);
  ASSERT_EQ(at_fast.size(), 2u);
  EXPECT_EQ(static_cast<std::uint32_t>(at_fast[0].mode), 9u);
  EXPECT_EQ(at_fast[1].header.source, "marker");
  const auto at_cyclone = to_cyclone.WaitFor(1);
  ASSERT_EQ(at_cyclone.size(), 1u);
  EXPECT_EQ(at_cyclone[0].header.source, "marker");

  auto cyclone_writer = cyclone->CreateWriter<msg::Diagnostics>("imp/test/enum", ReliableQos());
  EXPECT_THROW(cyclone_writer.Write(bad), TransportError);
}

}  // namespace
}  // namespace imp::transport::testing
