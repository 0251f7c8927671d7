// Configuration parsing and validation, and rejection of strings longer than their IDL bound.

#include <gtest/gtest.h>

#include "test_support.h"

namespace imp::transport::testing {
namespace {

constexpr int kDomainBase = 120;  // 120..121

TEST(VendorTest, ParsesBothNamesAndRejectsOthers) {
  EXPECT_EQ(ParseVendor("fastdds"), Vendor::kFastDds);
  EXPECT_EQ(ParseVendor("cyclone"), Vendor::kCyclone);
  EXPECT_EQ(ToString(Vendor::kFastDds), "fastdds");
  EXPECT_EQ(ToString(Vendor::kCyclone), "cyclone");
  EXPECT_THROW(ParseVendor("opendds"), TransportError);
  EXPECT_THROW(ParseVendor("FastDDS"), TransportError);
}

TEST(ConfigTest, RejectsInvalidConfigurations) {
  ParticipantConfig bad_domain = Config(Vendor::kFastDds, 231, "bad");
  EXPECT_THROW(CreateParticipant(bad_domain), TransportError);
  ParticipantConfig bad_peer = Config(Vendor::kCyclone, kDomainBase, "bad");
  bad_peer.unicast_peers = {"not-an-address"};
  EXPECT_THROW(CreateParticipant(bad_peer), TransportError);
  ParticipantConfig remote_peer = Config(Vendor::kFastDds, kDomainBase, "bad");
  remote_peer.unicast_peers = {"192.0.2.7"};  // loopback_only forbids non-loopback peers
  EXPECT_THROW(CreateParticipant(remote_peer), TransportError);
}

TEST(ConfigTest, DiscoveryServersAreCheckedAndOnlyFastDdsHasAClient) {
  ParticipantConfig cyclone = Config(Vendor::kCyclone, kDomainBase, "ds");
  cyclone.discovery_servers = {"127.0.0.1:11811"};
  try {
    CreateParticipant(cyclone);
    ADD_FAILURE() << "a Cyclone participant accepted a discovery server";
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("no discovery-server client"), std::string::npos)
        << e.what();
  }
  for (const char* bad : {"127.0.0.1", "127.0.0.1:0", "127.0.0.1:70000", "host:11811"}) {
    ParticipantConfig c = Config(Vendor::kFastDds, kDomainBase, "ds");
    c.discovery_servers = {bad};
    EXPECT_THROW(CreateParticipant(c), TransportError) << bad;
  }
}

// Fast DDS re-arms deadline timers in whole milliseconds; below 2 ms it would spin.
TEST(ConfigTest, FastDdsRefusesDeadlinesItCannotTimeCycloneTakesThem) {
  contract::TopicQos qos;
  qos.deadline = std::chrono::microseconds(1500);
  auto fast = CreateParticipant(Config(Vendor::kFastDds, kDomainBase + 1, "short_deadline"));
  EXPECT_THROW(fast->CreateWriter<msg::Wrench>("imp/test/short_deadline", qos), TransportError);
  EXPECT_THROW(fast->CreateReader<msg::Wrench>("imp/test/short_deadline", qos), TransportError);
  qos.deadline = std::chrono::milliseconds(2);
  EXPECT_NO_THROW(fast->CreateWriter<msg::Wrench>("imp/test/short_deadline", qos));
  qos.deadline = std::chrono::microseconds(1500);
  auto cyclone = CreateParticipant(Config(Vendor::kCyclone, kDomainBase + 1, "short_deadline"));
  EXPECT_NO_THROW(cyclone->CreateWriter<msg::Wrench>("imp/test/short_deadline", qos));
}

class BoundsTest : public ::testing::TestWithParam<Vendor> {};

TEST_P(BoundsTest, OverlongStringsThrowAndBadQosIsRejected) {
  const int domain = kDomainBase + (GetParam() == Vendor::kFastDds ? 0 : 1);
  auto participant = CreateParticipant(Config(GetParam(), domain, "bounds"));
  EXPECT_EQ(participant->vendor(), GetParam());
  EXPECT_EQ(participant->domain_id(), domain);

  auto states =
      participant->CreateWriter<msg::JointState>("imp/test/bounds_state", contract::TopicQos{});
  msg::JointState state = MakeSample<msg::JointState>(0);
  state.header.source = FilledString(msg::Header::kSourceMaxLength + 1, 0);
  EXPECT_THROW(states.Write(state), TransportError);
  state.header.source = FilledString(msg::Header::kSourceMaxLength, 0);
  EXPECT_NO_THROW(states.Write(state));

  auto diagnostics =
      participant->CreateWriter<msg::Diagnostics>("imp/test/bounds_diag", contract::TopicQos{});
  msg::Diagnostics diag = MakeSample<msg::Diagnostics>(0);
  diag.reason = FilledString(msg::Diagnostics::kReasonMaxLength + 1, 0);
  EXPECT_THROW(diagnostics.Write(diag), TransportError);

  contract::TopicQos negative_depth;
  negative_depth.history_depth = -1;
  EXPECT_THROW(participant->CreateReader<msg::Wrench>("imp/test/bounds_wrench", negative_depth),
               TransportError);
  // The same topic name with another type is refused.
  EXPECT_THROW(
      participant->CreateReader<msg::Wrench>("imp/test/bounds_state", contract::TopicQos{}),
      TransportError);
}

INSTANTIATE_TEST_SUITE_P(Vendors, BoundsTest, ::testing::ValuesIn(AllVendors()), VendorName);

}  // namespace
}  // namespace imp::transport::testing
