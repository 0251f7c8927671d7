// --observers (imp_run --record: 1): a writer's peer requirement counts the observer's reader
// beyond the system's, on real participants of each vendor. A writer sends only to the readers
// it has matched, so a recorder that a writer has not matched yet loses the run's first samples
// although its own reader reports the writer matched. Domains 171 and 172.

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "imp/transport/transport.h"
#include "runtime/component.h"
#include "test_support.h"

namespace imp {
namespace {

using namespace std::chrono_literals;

transport::ParticipantConfig Loopback(transport::Vendor vendor, int domain,
                                      const std::string& name) {
  transport::ParticipantConfig c;
  c.vendor = vendor;
  c.domain_id = domain;
  c.name = name;
  return c;
}

class ObserversTest : public ::testing::TestWithParam<transport::Vendor> {};

TEST_P(ObserversTest, AWriterIsReadyOnlyOnceTheObserversReaderMatchedToo) {
  const transport::Vendor vendor = GetParam();
  const int domain = vendor == transport::Vendor::kFastDds ? 171 : 172;
  auto pub = transport::CreateParticipant(Loopback(vendor, domain, "observers_pub"));
  auto sub = transport::CreateParticipant(Loopback(vendor, domain, "observers_sub"));
  contract::TopicQos qos;  // best effort, volatile: what the wall-clock periodic class offers
  auto writer = pub->CreateWriter<msg::JointState>("imp/test/observers", qos);

  runtime::ProcessContext recorded, plain;
  recorded.options.observers = 1;
  const runtime::PeerRequirement with_recorder =
      runtime::ReadersMatched(recorded, "JointState reader (controller)", writer, 1);
  const runtime::PeerRequirement without =
      runtime::ReadersMatched(plain, "JointState reader (controller)", writer, 1);
  EXPECT_EQ(with_recorder.what, "JointState reader (controller) and 1 observer(s)");
  EXPECT_EQ(without.what, "JointState reader (controller)");
  EXPECT_FALSE(with_recorder.met());
  EXPECT_FALSE(without.met());

  auto controller = sub->CreateReader<msg::JointState>("imp/test/observers", qos);
  ASSERT_TRUE(writer.WaitForMatch(1, 15s));
  EXPECT_TRUE(without.met());
  EXPECT_FALSE(with_recorder.met());  // the system's reader alone is not enough

  auto recorder = sub->CreateReader<msg::JointState>("imp/test/observers", qos);
  ASSERT_TRUE(writer.WaitForMatch(2, 15s));
  EXPECT_TRUE(with_recorder.met());
}

INSTANTIATE_TEST_SUITE_P(Vendors, ObserversTest,
                         ::testing::ValuesIn(transport::testing::AllVendors()),
                         transport::testing::VendorName);

}  // namespace
}  // namespace imp
