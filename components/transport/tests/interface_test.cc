// ParticipantConfig::interface_address: every vendor pair matches and delivers over the one
// chosen interface (here 127.0.0.1, through the non-loopback-only path); bad addresses are refused.

#include <gtest/gtest.h>

#include "test_support.h"

namespace imp::transport::testing {
namespace {

constexpr int kDomainBase = 126;  // 126..129

ParticipantConfig OnInterface(Vendor vendor, int domain, const std::string& name) {
  ParticipantConfig config = Config(vendor, domain, name);
  config.loopback_only = false;
  config.interface_address = "127.0.0.1";
  return config;
}

class InterfaceTest : public ::testing::TestWithParam<VendorPair> {};

TEST_P(InterfaceTest, ParticipantsOnOneInterfaceMatchAndDeliver) {
  const VendorPair pair = GetParam();
  const int domain = kDomainBase + pair.domain_offset;
  auto pub = CreateParticipant(OnInterface(pair.writer, domain, "if_pub"));
  auto sub = CreateParticipant(OnInterface(pair.reader, domain, "if_sub"));
  contract::TopicQos qos;
  qos.reliable = true;
  qos.transient_local = true;  // the sample written before matching still arrives
  Collector<msg::JointState> received;
  auto writer = pub->CreateWriter<msg::JointState>("imp/test/interface", qos);
  writer.Write(MakeJointState(7));
  auto reader = sub->CreateReader<msg::JointState>(
      "imp/test/interface", qos, [&](const msg::JointState& s) { received.Add(s); });
  ASSERT_TRUE(reader.WaitForMatch(1, kWait)) << "reader never matched a writer";
  const std::vector<msg::JointState> got = received.WaitFor(1);
  ASSERT_EQ(got.size(), 1u);
  ExpectSame(got[0], MakeJointState(7));
}

INSTANTIATE_TEST_SUITE_P(Pairs, InterfaceTest, ::testing::ValuesIn(AllPairs()), PairName);

TEST(InterfaceConfigTest, RejectsBadInterfaceAddresses) {
  ParticipantConfig not_ipv4 = OnInterface(Vendor::kFastDds, kDomainBase, "bad");
  not_ipv4.interface_address = "eth0";
  EXPECT_THROW(CreateParticipant(not_ipv4), TransportError);
  ParticipantConfig loopback = OnInterface(Vendor::kCyclone, kDomainBase, "bad");
  loopback.loopback_only = true;  // an interface contradicts loopback_only
  EXPECT_THROW(CreateParticipant(loopback), TransportError);
}

}  // namespace
}  // namespace imp::transport::testing
