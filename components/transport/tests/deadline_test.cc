// A reader with a 10 ms requested deadline whose writer falls silent must report a missed
// deadline within a bounded wait, for every vendor pair; the writer reports its offered deadline.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "test_support.h"

namespace imp::transport::testing {
namespace {

constexpr int kDomainBase = 112;  // 112..115

class DeadlineTest : public ::testing::TestWithParam<VendorPair> {};

TEST_P(DeadlineTest, SilentWriterTriggersRequestedDeadlineMissed) {
  const VendorPair pair = GetParam();
  const int domain = kDomainBase + pair.domain_offset;
  auto pub = CreateParticipant(Config(pair.writer, domain, "deadline_pub"));
  auto sub = CreateParticipant(Config(pair.reader, domain, "deadline_sub"));

  contract::TopicQos qos;
  qos.reliable = true;
  qos.deadline = 10ms;  // offered == requested, so the endpoints are compatible
  Collector<msg::JointState> received;
  auto reader = sub->CreateReader<msg::JointState>(
      "imp/test/deadline", qos, [&](const msg::JointState& s) { received.Add(s); });
  auto writer = pub->CreateWriter<msg::JointState>("imp/test/deadline", qos);
  ASSERT_TRUE(writer.WaitForMatch(1, kWait));
  ASSERT_TRUE(reader.WaitForMatch(1, kWait));

  // Deadlines are monitored per instance once it has data: write until a sample arrives (see
  // WarmUp), then go silent and expect new missed-deadline events on both sides.
  ASSERT_TRUE(WarmUp(writer, received, MakeJointState(1))) << "no sample arrived";
  const std::uint64_t reader_before = reader.RequestedDeadlineMissed();
  const std::uint64_t writer_before = writer.OfferedDeadlineMissed();

  EXPECT_TRUE(reader.WaitFor(
      [&](const ReaderStatus& s) { return s.requested_deadline_missed > reader_before; }, kWait))
      << "no requested-deadline-missed event";
  EXPECT_TRUE(writer.WaitFor(
      [&](const WriterStatus& s) { return s.offered_deadline_missed > writer_before; }, kWait))
      << "no offered-deadline-missed event";
  EXPECT_EQ(reader.Status().incompatible_qos, 0u);
}

// The system's numbers: period h = 2.5 ms, deadline 2 h. A writer that stops is noticed by the
// reader within 2 periods of its last sample (asserted with one period of scheduling slack on
// top, and the measured delay printed), and not before: Fast DDS 2.9 alone would fire after
// 4 ms (it floors its timer to whole milliseconds; the backend compensates).
TEST_P(DeadlineTest, StoppedPeriodicWriterIsNoticedWithinTwoPeriods) {
  const VendorPair pair = GetParam();
  const int domain = 126 + pair.domain_offset;  // 126..129
  auto pub = CreateParticipant(Config(pair.writer, domain, "period_pub"));
  auto sub = CreateParticipant(Config(pair.reader, domain, "period_sub"));
  constexpr auto kPeriod = std::chrono::microseconds(2500);
  contract::TopicQos qos;
  qos.deadline = 2 * kPeriod;
  Collector<msg::JointState> received;
  auto reader = sub->CreateReader<msg::JointState>(
      "imp/test/period", qos, [&](const msg::JointState& s) { received.Add(s); });
  auto writer = pub->CreateWriter<msg::JointState>("imp/test/period", qos);
  ASSERT_TRUE(writer.WaitForMatch(1, kWait));
  ASSERT_TRUE(reader.WaitForMatch(1, kWait));
  ASSERT_TRUE(WarmUp(writer, received, MakeJointState(1))) << "no sample arrived";
  auto next = std::chrono::steady_clock::now();
  for (int i = 0; i < 40; ++i) {  // 0.1 s at the control rate (pacing, not synchronisation)
    writer.Write(MakeJointState(100 + i));
    next += kPeriod;
    std::this_thread::sleep_until(next);
  }
  const std::uint64_t before = reader.RequestedDeadlineMissed();
  writer.Write(MakeJointState(200));
  const auto last_write = std::chrono::steady_clock::now();
  ASSERT_TRUE(reader.WaitFor(
      [&](const ReaderStatus& s) { return s.requested_deadline_missed > before; }, kWait));
  const auto delay = std::chrono::steady_clock::now() - last_write;
  const double periods = std::chrono::duration<double>(delay) / kPeriod;
  std::printf("%s: deadline event %.2f periods after the last sample\n",
              PairName(::testing::TestParamInfo<VendorPair>(pair, 0)).c_str(), periods);
  EXPECT_LE(periods, 3.0);
  EXPECT_GE(periods, 1.9);  // 0.25 ms for the sample's own delivery after Write returned
}

TEST_P(DeadlineTest, WriterWithoutDeadlineDoesNotMatchReaderWithDeadline) {
  const VendorPair pair = GetParam();
  const int domain = kDomainBase + 4 + pair.domain_offset;  // 116..119
  auto pub = CreateParticipant(Config(pair.writer, domain, "mismatch_pub"));
  auto sub = CreateParticipant(Config(pair.reader, domain, "mismatch_sub"));

  contract::TopicQos requested;
  requested.reliable = true;
  requested.deadline = 10ms;
  contract::TopicQos offered;  // best effort, infinite deadline: incompatible on two counts
  auto reader = sub->CreateReader<msg::JointState>("imp/test/mismatch", requested);
  auto writer = pub->CreateWriter<msg::JointState>("imp/test/mismatch", offered);

  EXPECT_TRUE(reader.WaitFor([](const ReaderStatus& s) { return s.incompatible_qos >= 1; }, kWait))
      << "reader never reported the incompatible writer";
  EXPECT_EQ(reader.MatchedWriters(), 0);
  EXPECT_EQ(writer.MatchedReaders(), 0);
}

INSTANTIATE_TEST_SUITE_P(VendorPairs, DeadlineTest, ::testing::ValuesIn(AllPairs()), PairName);

}  // namespace
}  // namespace imp::transport::testing
