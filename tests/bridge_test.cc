// imp_bridge's forwarding (tools/bridge/vendor_bridge.h) between a Fast DDS participant on one
// domain and a Cyclone participant on another, so that the two sides meet only through the
// bridge: every sample crosses each way unchanged, none comes back where it came from, and a
// reader behind the bridge still sees its writer's deadline and liveliness lapse.

#include <gtest/gtest.h>

#include <algorithm>

#include "bridge/vendor_bridge.h"
#include "imp/contract/topics.h"
#include "imp/error.h"
#include "test_support.h"

namespace imp::bridge {
namespace {

namespace tp = imp::transport;
using namespace std::chrono_literals;
using tp::testing::Collector;
using tp::testing::kWait;

constexpr int kDomainA = 153;  // 153..156: two per test, each side on its own
constexpr const char* kTopic = contract::kJointState;

contract::QosProfile Profile(const contract::TopicQos& periodic) {
  contract::QosProfile p;
  p.periodic = p.periodic_ahead = p.state = p.diagnostics = p.command = periodic;
  return p;
}

BridgeOptions JointStateOnly() {
  BridgeOptions o;
  o.topics.clear();
  for (const contract::TopicInfo& t : contract::AllTopics()) {
    if (std::string(t.name) == kTopic) o.topics.push_back(t);
  }
  o.b_sources = {"plant"};
  return o;
}

// Two sides that meet only through a bridge: `a` (Fast DDS, `domain`) and `b` (Cyclone,
// domain + 1), and the bridge's own participant on each.
struct Sides {
  explicit Sides(int domain)
      : a(tp::CreateParticipant(tp::testing::Config(tp::Vendor::kFastDds, domain, "a"))),
        b(tp::CreateParticipant(tp::testing::Config(tp::Vendor::kCyclone, domain + 1, "b"))),
        bridge_a(
            tp::CreateParticipant(tp::testing::Config(tp::Vendor::kFastDds, domain, "bridge_a"))),
        bridge_b(tp::CreateParticipant(
            tp::testing::Config(tp::Vendor::kCyclone, domain + 1, "bridge_b"))) {}
  std::unique_ptr<tp::Participant> a, b, bridge_a, bridge_b;
};

msg::JointState Sample(const char* source, int i) {
  msg::JointState s = tp::testing::MakeSample<msg::JointState>(i);
  s.header.source = source;
  s.header.seq = static_cast<std::uint64_t>(i);
  return s;
}

std::size_t CountFrom(const std::vector<msg::JointState>& v, const std::string& source) {
  return static_cast<std::size_t>(std::count_if(
      v.begin(), v.end(), [&](const msg::JointState& s) { return s.header.source == source; }));
}

// Writes samples of `source` until `to` has one of them: the path through the bridge is up.
void WarmUp(tp::Writer<msg::JointState>& w, Collector<msg::JointState>& to, const char* source) {
  const auto give_up = std::chrono::steady_clock::now() + kWait;
  while (std::chrono::steady_clock::now() < give_up) {
    w.Write(Sample(source, 0));
    if (CountFrom(to.WaitFor(1, 20ms), source) > 0) return;
  }
  FAIL() << "no sample of " << source << " crossed the bridge";
}

TEST(VendorBridgeTest, ForwardsEveryTopicSampleEachWayAndNeverBack) {
  contract::TopicQos qos;
  qos.reliable = true;
  qos.history_depth = 0;  // keep all: this test is about the bridge, not about history depth
  Sides sides(kDomainA);
  auto& [a, b, bridge_a, bridge_b] = sides;
  Collector<msg::JointState> on_a, on_b;
  auto reader_a = a->CreateReader<msg::JointState>(kTopic, qos, [&](auto& s) { on_a.Add(s); });
  auto reader_b = b->CreateReader<msg::JointState>(kTopic, qos, [&](auto& s) { on_b.Add(s); });
  auto writer_a = a->CreateWriter<msg::JointState>(kTopic, qos);  // "joint_io", side A
  auto writer_b = b->CreateWriter<msg::JointState>(kTopic, qos);  // "plant", side B
  VendorBridge bridge(*bridge_a, *bridge_b, Profile(qos), JointStateOnly());
  // Warm-up samples have seq 0; the run's 1..kSamples. A path that never comes up ends the test
  // here, with its message, instead of running into ctest's timeout through the waits below.
  ASSERT_NO_FATAL_FAILURE(WarmUp(writer_a, on_b, "joint_io"));
  ASSERT_NO_FATAL_FAILURE(WarmUp(writer_b, on_a, "plant"));

  constexpr std::uint64_t kSamples = 300;
  std::vector<msg::JointState> sent_a, sent_b;
  for (std::uint64_t i = 1; i <= kSamples; ++i) {
    sent_a.push_back(Sample("joint_io", static_cast<int>(i)));
    sent_b.push_back(Sample("plant", static_cast<int>(i)));
    writer_a.Write(sent_a.back());
    writer_b.Write(sent_b.back());
  }
  // An impostor of an A source on side B must not be forwarded: the same guard keeps the bridge
  // from echoing its own writes back. Then a sentinel that is forwarded, after everything else.
  writer_b.Write(Sample("joint_io", kSamples + 1));
  writer_b.Write(Sample("plant", kSamples + 2));
  writer_a.Write(Sample("joint_io", kSamples + 3));
  auto run_of = [&](Collector<msg::JointState>& c, const std::string& source) {
    std::vector<msg::JointState> out;
    for (const auto& s : c.WaitFor(0)) {
      if (s.header.source == source && s.header.seq >= 1) out.push_back(s);
    }
    return out;
  };
  auto arrived = [&](Collector<msg::JointState>& c, const char* source, std::uint64_t seq) {
    const auto give_up = std::chrono::steady_clock::now() + kWait;
    while (std::chrono::steady_clock::now() < give_up) {
      for (const auto& s : run_of(c, source)) {
        if (s.header.seq == seq) return true;
      }
      c.WaitFor(c.WaitFor(0).size() + 1, 50ms);  // wakes on the next sample
    }
    return false;
  };
  ASSERT_TRUE(arrived(on_a, "plant", kSamples + 2)) << "B's sentinel did not reach A";
  ASSERT_TRUE(arrived(on_b, "joint_io", kSamples + 3)) << "A's sentinel did not reach B";

  // Each side received the other's samples unchanged, in order, each once; and its own only
  // once (directly, never again through the bridge); the impostor stayed on B.
  std::vector<msg::JointState> a_at_b;  // without the impostor, which B's reader sees directly
  for (const auto& s : run_of(on_b, "joint_io")) {
    if (s.header.seq != kSamples + 1) a_at_b.push_back(s);
  }
  const auto b_at_a = run_of(on_a, "plant");
  ASSERT_EQ(a_at_b.size(), kSamples + 1);
  ASSERT_EQ(b_at_a.size(), kSamples + 1);
  for (std::size_t i = 0; i < kSamples; ++i) {
    tp::testing::ExpectSame(sent_a[i], a_at_b[i]);
    tp::testing::ExpectSame(sent_b[i], b_at_a[i]);
  }
  const auto own_at_a = run_of(on_a, "joint_io");
  EXPECT_EQ(own_at_a.size(), kSamples + 1) << "A's samples came back, or the impostor crossed";
  for (const auto& s : own_at_a) EXPECT_NE(s.header.seq, kSamples + 1) << "the impostor crossed";

  const BridgeTopicStats stats = bridge.Stats().at(0);
  EXPECT_EQ(stats.topic, kTopic);
  EXPECT_GE(stats.a_to_b, kSamples + 1);
  EXPECT_GE(stats.b_to_a, kSamples + 1);
  EXPECT_EQ(stats.write_errors, 0u);
}

// The bridge's writer offers the topic's deadline and asserts manual liveliness only by
// forwarding: when the real writer stops, the reader behind the bridge is told both.
TEST(VendorBridgeTest, ReaderBehindTheBridgeSeesItsWriterFallSilent) {
  contract::TopicQos qos;
  qos.deadline = 20ms;
  qos.liveliness_lease = 100ms;
  qos.liveliness_kind = contract::LivelinessKind::kManualByTopic;
  Sides sides(kDomainA + 2);
  auto& [a, b, bridge_a, bridge_b] = sides;
  Collector<msg::JointState> on_b;
  auto reader_b = b->CreateReader<msg::JointState>(kTopic, qos, [&](auto& s) { on_b.Add(s); });
  auto writer_a = a->CreateWriter<msg::JointState>(kTopic, qos);
  VendorBridge bridge(*bridge_a, *bridge_b, Profile(qos), JointStateOnly());
  ASSERT_NO_FATAL_FAILURE(WarmUp(writer_a, on_b, "joint_io"));
  ASSERT_TRUE(
      reader_b.WaitFor([](const tp::ReaderStatus& s) { return s.alive_writers == 1; }, kWait));
  const tp::ReaderStatus before = reader_b.Status();
  EXPECT_EQ(before.incompatible_qos, 0u);
  // Silence from here on.
  EXPECT_TRUE(reader_b.WaitFor(
      [&](const tp::ReaderStatus& s) {
        return s.requested_deadline_missed > before.requested_deadline_missed;
      },
      kWait))
      << "no deadline event behind the bridge";
  EXPECT_TRUE(reader_b.WaitFor(
      [&](const tp::ReaderStatus& s) { return s.liveliness_lost > before.liveliness_lost; }, kWait))
      << "no liveliness event behind the bridge";
}

}  // namespace
}  // namespace imp::bridge

namespace imp::bridge {
namespace {

// As imp_bridge runs it (contract directions): with the controller behind the bridge (side B),
// JointCommand gets a bridge writer on side A only and JointState (joint_io's, side A) one on
// side B only, so joint_io sees one JointCommand writer, not a silent second one; Diagnostics,
// which every component writes, both ways. (Domains of the first test: these tests run alone.)
TEST(VendorBridgeTest, ContractDirectionsMakeAWriterOnlyWhereThePublishersSendTo) {
  BridgeOptions o;
  o.b_sources = {"impedance_controller"};
  o.contract_directions = true;
  const auto topic = [](const char* name) {
    for (const contract::TopicInfo& t : contract::AllTopics()) {
      if (std::string(t.name) == name) return t;
    }
    throw Error(std::string("no topic ") + name);
  };
  using Ways = std::pair<bool, bool>;  // {A to B, B to A}
  EXPECT_EQ(Directions(topic(contract::kJointCommand), o), Ways(false, true));
  EXPECT_EQ(Directions(topic(contract::kJointState), o), Ways(true, false));
  EXPECT_EQ(Directions(topic(contract::kDiagnostics), o), Ways(true, true));
  EXPECT_EQ(Directions(topic(contract::kModeCommand), o), Ways(true, false));  // the operator's
  BridgeOptions generic = o;
  generic.contract_directions = false;
  EXPECT_EQ(Directions(topic(contract::kJointCommand), generic), Ways(true, true));

  contract::TopicQos qos;
  qos.reliable = true;
  Sides sides(kDomainA);
  auto& [a, b, bridge_a, bridge_b] = sides;
  const auto ignore = [](const auto&) {};
  auto a_command = a->CreateReader<msg::JointCommand>(contract::kJointCommand, qos, ignore);
  auto b_command = b->CreateReader<msg::JointCommand>(contract::kJointCommand, qos, ignore);
  auto a_state = a->CreateReader<msg::JointState>(contract::kJointState, qos, ignore);
  auto b_state = b->CreateReader<msg::JointState>(contract::kJointState, qos, ignore);
  auto a_diagnostics = a->CreateReader<msg::Diagnostics>(contract::kDiagnostics, qos, ignore);
  auto b_diagnostics = b->CreateReader<msg::Diagnostics>(contract::kDiagnostics, qos, ignore);
  VendorBridge bridge(*bridge_a, *bridge_b, Profile(qos), o);
  EXPECT_TRUE(a_command.WaitForMatch(1, kWait));
  EXPECT_TRUE(b_state.WaitForMatch(1, kWait));
  EXPECT_TRUE(a_diagnostics.WaitForMatch(1, kWait));
  EXPECT_TRUE(b_diagnostics.WaitForMatch(1, kWait));
  // Discovered with the writers above (Diagnostics' are made last), so absent, not late.
  EXPECT_EQ(b_command.MatchedWriters(), 0);
  EXPECT_EQ(a_state.MatchedWriters(), 0);
}

}  // namespace
}  // namespace imp::bridge
