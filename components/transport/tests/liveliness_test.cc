// A writer whose process dies (SIGKILL: no goodbye on the wire) must be reported by the reader
// as liveliness lost within a bounded time, for every vendor pair: joint_io's backstop for a
// controller that is gone (docs/safety.md). A third process keeps an automatic-liveliness writer
// alive meanwhile, as the plant does in the system: with automatic liveliness on the stream,
// Fast DDS 2.9 would then never report the loss (Fast-DDS #4373); manual_by_topic does.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "test_support.h"

extern char** environ;

namespace imp::transport::testing {
namespace {

constexpr int kDomainBase = 132;  // 132..135
constexpr auto kLease = std::chrono::milliseconds(25);

contract::TopicQos LivelyQos() {
  contract::TopicQos qos;
  qos.liveliness_lease = kLease;
  qos.liveliness_kind =
      contract::LivelinessKind::kManualByTopic;  // as the system's periodic streams
  return qos;
}

// A writer in its own process (tests/lively_writer.cc), started with posix_spawn: a fork of this
// process would inherit the middleware's threads' locks half-taken.
pid_t StartWriter(Vendor vendor, int domain, const char* topic, const char* kind) {
  const std::string v(ToString(vendor)), d = std::to_string(domain),
                                         lease = std::to_string(kLease.count());
  const char* argv[] = {IMP_LIVELY_WRITER, v.c_str(), d.c_str(), topic, kind,
                        lease.c_str(),     nullptr};
  pid_t pid = -1;
  if (posix_spawn(&pid, IMP_LIVELY_WRITER, nullptr, nullptr, const_cast<char**>(argv), environ) !=
      0) {
    return -1;
  }
  return pid;
}

class LivelinessTest : public ::testing::TestWithParam<VendorPair> {};

TEST_P(LivelinessTest, KilledWriterIsReportedAsLivelinessLost) {
  const VendorPair pair = GetParam();
  const int domain = kDomainBase + pair.domain_offset;
  contract::TopicQos automatic;
  automatic.liveliness_lease = kLease;
  const pid_t bystander = StartWriter(pair.writer, domain, "imp/test/bystander", "automatic");
  const pid_t child = StartWriter(pair.writer, domain, "imp/test/lively", "manual_by_topic");
  ASSERT_GT(bystander, 0);
  ASSERT_GT(child, 0);
  auto participant = CreateParticipant(Config(pair.reader, domain, "lively_reader"));
  Collector<msg::JointState> received;
  auto reader = participant->CreateReader<msg::JointState>(
      "imp/test/lively", LivelyQos(), [&](const msg::JointState& s) { received.Add(s); });
  Collector<msg::JointState> bystanders;
  auto bystander_reader = participant->CreateReader<msg::JointState>(
      "imp/test/bystander", automatic, [&](const msg::JointState& s) { bystanders.Add(s); });
  const bool delivered = reader.WaitForMatch(1, kWait) && received.WaitFor(3).size() >= 3 &&
                         bystanders.WaitFor(3).size() >= 3;
  const std::uint64_t before = reader.LivelinessLost();
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(delivered) << "the writer's samples never arrived";
  const auto killed = std::chrono::steady_clock::now();
  EXPECT_TRUE(
      reader.WaitFor([&](const ReaderStatus& s) { return s.liveliness_lost > before; }, kWait))
      << "no liveliness-lost event after the writer's process was killed";
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - killed).count();
  std::printf("%s: liveliness lost %.0f ms after SIGKILL (lease %lld ms)\n",
              PairName(::testing::TestParamInfo<VendorPair>(pair, 0)).c_str(), ms,
              static_cast<long long>(kLease.count()));
  EXPECT_LE(ms, 10.0 * kLease.count());
  kill(bystander, SIGKILL);
  waitpid(bystander, &status, 0);
}

INSTANTIATE_TEST_SUITE_P(VendorPairs, LivelinessTest, ::testing::ValuesIn(AllPairs()), PairName);

}  // namespace
}  // namespace imp::transport::testing
