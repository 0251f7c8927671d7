// Real time for a process (runtime::MakeProcessRealtime, as RunProcess calls it): the calling
// thread moves to SCHED_FIFO at the process's priority with the memory locked; the
// participant made afterwards has every middleware thread at SCHED_FIFO by inheritance; threads
// made before (a SCHED_IDLE one, the idle poller's kind; a normal one, as the log writer) keep
// their policy. On real participants of each vendor. Needs CAP_SYS_NICE and CAP_IPC_LOCK (root
// in CI); skipped without. Domains 176 and 177.

#include "runtime/realtime.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include "imp/transport/transport.h"
#include "runtime/stop_signal.h"
#include "support/threads.h"
#include "test_support.h"

namespace imp {
namespace {

using namespace std::chrono_literals;

using test::CountPolicy;
using test::ThreadPolicies;

// VmLck of /proc/self/status, in kB.
long LockedKb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  long kb = 0;
  while (status >> key) {
    if (key == "VmLck:") status >> kb;
  }
  return kb;
}

// Back to normal: every SCHED_FIFO thread to SCHED_OTHER, memory unlocked, so that the next
// test of this binary (run in one process outside ctest) starts as a process does.
void BackToNormal() {
  sched_param p{};
  for (const auto& [tid, policy] : ThreadPolicies()) {
    if (policy == SCHED_FIFO) sched_setscheduler(tid, SCHED_OTHER, &p);
  }
  munlockall();
}

bool MayRealtime() {  // CAP_SYS_NICE: try it on a thread of its own, which then ends
  bool ok = false;
  std::thread([&ok] {
    sched_param p{};
    p.sched_priority = 1;
    ok = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  }).join();
  return ok;
}

class RealtimeTest : public ::testing::TestWithParam<transport::Vendor> {};

TEST_P(RealtimeTest, TheMiddlewareInheritsItAndEarlierThreadsKeepTheirPolicy) {
  if (!MayRealtime()) GTEST_SKIP() << "SCHED_FIFO not permitted here";
  const transport::Vendor vendor = GetParam();
  runtime::StopSignal stop;  // first, as in a process main: it blocks the signals for all
  std::atomic<bool> started{false}, done{false};
  std::thread idle([&] {  // as the idle poller's spinners: SCHED_IDLE, to be left so
    sched_param p{};
    pthread_setschedparam(pthread_self(), SCHED_IDLE, &p);
    started = true;
    while (!done) std::this_thread::sleep_for(1ms);
  });
  while (!started) std::this_thread::yield();
  const std::map<int, int> before = ThreadPolicies();  // this one, the signal waiter, the idle one
  ASSERT_EQ(CountPolicy(before, SCHED_IDLE), 1);
  const int normal_before = CountPolicy(before, SCHED_OTHER);

  EXPECT_EQ(runtime::MakeProcessRealtime(20), "");
  sched_param p{};
  int policy = 0;
  pthread_getschedparam(pthread_self(), &policy, &p);
  EXPECT_EQ(policy, SCHED_FIFO);
  EXPECT_EQ(p.sched_priority, 20);
  EXPECT_GT(LockedKb(), 0);

  transport::ParticipantConfig c;
  c.vendor = vendor;
  c.domain_id = vendor == transport::Vendor::kFastDds ? 176 : 177;
  c.name = "realtime_test";
  std::unique_ptr<transport::Participant> participant = transport::CreateParticipant(c);
  const std::map<int, int> after = ThreadPolicies();
  EXPECT_GT(after.size(), before.size());  // the middleware's threads
  EXPECT_EQ(CountPolicy(after, SCHED_IDLE), 1);
  // Normal: the threads made before but this one; every one made after: SCHED_FIFO.
  EXPECT_EQ(CountPolicy(after, SCHED_OTHER), normal_before - 1);
  EXPECT_EQ(CountPolicy(after, SCHED_FIFO), static_cast<int>(after.size() - before.size()) + 1);
  participant.reset();
  done = true;
  idle.join();
  BackToNormal();
}

INSTANTIATE_TEST_SUITE_P(Vendors, RealtimeTest,
                         ::testing::ValuesIn(transport::testing::AllVendors()),
                         transport::testing::VendorName);

}  // namespace
}  // namespace imp
