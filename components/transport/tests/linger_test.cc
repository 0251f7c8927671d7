// A writer's deletion waits for its readers to acknowledge what it wrote (so that a repair of a
// lost sample still happens when a process stops right after its last write), and no longer
// than a bound when a reader never acknowledges (Fast DDS: the participant's budget, linger.h;
// Cyclone: its own linger): a reader in a process of its own (stopped_reader.cc), stopped with
// SIGSTOP. Domains 131 and 158.

#include "src/linger.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <string>

#include "test_support.h"

extern char** environ;

namespace imp::transport::testing {
namespace {

TEST(LingerBudget, StartsAtTheFirstCallAndNeverGoesBelowZero) {
  transport::detail::LingerBudget budget(std::chrono::milliseconds(20));
  const auto first = budget.Remaining();
  EXPECT_LE(first, std::chrono::milliseconds(20));
  EXPECT_GT(first, std::chrono::milliseconds(15));
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(25);
  while (std::chrono::steady_clock::now() < until) {
  }  // spinning on the clock: the budget is measured on it
  EXPECT_EQ(budget.Remaining(), std::chrono::nanoseconds(0));
}

// The reader's process, its stdout in `log`.
pid_t StartReader(Vendor vendor, int domain, const std::string& topic, const std::string& log) {
  const std::string v(ToString(vendor)), d = std::to_string(domain);
  const char* argv[] = {IMP_STOPPED_READER, v.c_str(), d.c_str(), topic.c_str(), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc =
      posix_spawn(&pid, IMP_STOPPED_READER, &actions, nullptr, const_cast<char**>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

double SecondsToDelete(std::unique_ptr<Writer<msg::JointState>>& writer) {
  const auto start = std::chrono::steady_clock::now();
  writer.reset();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class LingerTest : public ::testing::TestWithParam<Vendor> {};

TEST_P(LingerTest, AWriterWaitsForAcknowledgmentsAtDeletionWithinTheBudget) {
  const Vendor vendor = GetParam();
  const int domain = vendor == Vendor::kFastDds ? 131 : 158;
  const std::string topic = "imp/test/linger";
  const std::string log = ::testing::TempDir() + "/stopped_reader_" + std::to_string(domain);
  const pid_t reader = StartReader(vendor, domain, topic, log);
  ASSERT_GT(reader, 0);
  ParticipantConfig config;
  config.vendor = vendor;
  config.domain_id = domain;
  config.name = "linger_writer";
  auto participant = CreateParticipant(config);
  contract::TopicQos qos;
  qos.reliable = true;
  msg::JointState s;
  s.header.source = "linger_writer";

  // A live reader acknowledges at once: the deletion does not wait out the budget.
  auto writer = std::make_unique<Writer<msg::JointState>>(
      participant->CreateWriter<msg::JointState>(topic, qos));
  ASSERT_TRUE(writer->WaitForMatch(1, kWait));
  writer->Write(s);
  const double acknowledged_s = SecondsToDelete(writer);

  // A stopped one never does: the deletion waits the whole (now spent) budget, no longer. A
  // second participant, so that its budget is fresh.
  auto second = CreateParticipant(config);
  writer =
      std::make_unique<Writer<msg::JointState>>(second->CreateWriter<msg::JointState>(topic, qos));
  ASSERT_TRUE(writer->WaitForMatch(1, kWait));
  ASSERT_EQ(kill(reader, SIGSTOP), 0);
  s.header.seq = 1;
  writer->Write(s);
  const double unacknowledged_s = SecondsToDelete(writer);
  kill(reader, SIGKILL);
  int status = 0;
  waitpid(reader, &status, 0);
  std::printf("%s: writer deleted in %.3f s (acknowledged), %.3f s (reader stopped)\n",
              std::string(ToString(vendor)).c_str(), acknowledged_s, unacknowledged_s);
  // Fast DDS: our budget; Cyclone: its own linger of 1 s per writer (linger.h).
  const double budget_s =
      vendor == Vendor::kFastDds
          ? std::chrono::duration<double>(transport::detail::kWriterLinger).count()
          : 1.0;
  std::printf("bound %.3f s\n", budget_s);
  EXPECT_LT(acknowledged_s, 0.5 * budget_s);
  EXPECT_GE(unacknowledged_s, 0.9 * budget_s);
  EXPECT_LT(unacknowledged_s, budget_s + 0.5);
}

INSTANTIATE_TEST_SUITE_P(Vendors, LingerTest, ::testing::ValuesIn(AllVendors()), VendorName);

}  // namespace
}  // namespace imp::transport::testing
