// The platform helpers of wall-clock runs: CpuIdlePoller (one SCHED_IDLE thread per CPU this
// process may run on, gone when destroyed) and StallProbe (one SCHED_FIFO thread per CPU that
// counts its own late wake-ups).

#include "runtime/cpu_idle_poll.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "imp/error.h"
#include "runtime/cpus.h"
#include "runtime/periodic_clock.h"
#include "runtime/stall_probe.h"
#include "support/threads.h"

namespace imp::runtime {
namespace {

using test::ThreadsWithPolicy;

// True once no thread of this process has `policy` (within 2 s). A joined thread may still be
// listed in /proc/self/task for a moment: the kernel wakes the joiner before it reaps the task.
bool NoThreadsWithPolicy(int policy) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (ThreadsWithPolicy(policy) != 0) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::yield();
  }
  return true;
}

TEST(CpuIdlePoller, OneIdleThreadPerAllowedCpuWhileAlive) {
  cpu_set_t allowed;
  ASSERT_EQ(sched_getaffinity(0, sizeof(allowed), &allowed), 0);
  const int cpus = CPU_COUNT(&allowed);
  ASSERT_EQ(ThreadsWithPolicy(SCHED_IDLE), 0);
  {
    CpuIdlePoller poller;
    EXPECT_EQ(poller.cpus(), cpus);
    EXPECT_EQ(ThreadsWithPolicy(SCHED_IDLE), cpus);  // the constructor waited for them
    EXPECT_EQ(ThreadsWithPolicy(SCHED_FIFO), 0);     // never above normal threads
  }
  EXPECT_TRUE(NoThreadsWithPolicy(SCHED_IDLE));  // joined
}

TEST(StallProbe, OneRealtimeThreadPerCpuCountsItsWakeups) {
  cpu_set_t allowed;
  ASSERT_EQ(sched_getaffinity(0, sizeof(allowed), &allowed), 0);
  const int cpus = CPU_COUNT(&allowed);
  StallProbe probe(std::chrono::milliseconds(1), 1);
  const int fifo = ThreadsWithPolicy(SCHED_FIFO);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the time being measured
  const StallSummary s = probe.Stop();
  EXPECT_EQ(s.cpus, cpus);
  EXPECT_EQ(fifo, s.realtime_cpus);  // SCHED_FIFO where permitted (root here), from the start
  // About 200 wake-ups per CPU; a loaded machine may lose some of them to lateness.
  EXPECT_GE(s.wakeups, static_cast<std::uint64_t>(cpus) * 100);
  EXPECT_LE(s.wakeups, static_cast<std::uint64_t>(cpus) * 230);  // no catch-up bursts
  EXPECT_LE(s.late_over_5ms, s.late_over_1ms);
  EXPECT_LE(s.late_over_1ms, s.late_over_100us);
  EXPECT_GT(s.late_p50_us, 0.0);  // upper bucket edge: at least 10 us
  EXPECT_LE(s.late_p50_us, s.late_p99_us);
  EXPECT_LE(s.late_p99_us, s.late_max_us + 10.0);
  EXPECT_TRUE(NoThreadsWithPolicy(SCHED_FIFO));  // joined (seen listed once right after)
  EXPECT_EQ(probe.Stop().wakeups, s.wakeups);    // once
}

// A pause of the machine as the probe sees it: a SCHED_FIFO 99 thread spinning for 20 ms on
// every CPU keeps the probe's threads (FIFO 1) off them; the wake-up after it is kept as a
// pause of about that length, ending when the spinning did.
TEST(StallProbe, APauseOfEveryCpuIsKeptWithItsLengthAndEnd) {
  StallProbe probe(std::chrono::milliseconds(1), 1);
  if (ThreadsWithPolicy(SCHED_FIFO) == 0) GTEST_SKIP() << "no permission for SCHED_FIFO";
  constexpr std::uint64_t kSpinNs = 20000000;
  const std::uint64_t start = MonotonicNs();
  std::atomic<int> realtime{0};
  std::vector<std::thread> spinners;
  for (int cpu : AllowedCpus()) {
    spinners.emplace_back([&, cpu] {
      PinThisThreadTo(cpu);
      sched_param p{};
      p.sched_priority = 99;
      if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0) ++realtime;
      while (MonotonicNs() < start + kSpinNs) {
      }
    });
  }
  for (std::thread& t : spinners) t.join();
  const std::uint64_t end = MonotonicNs();
  const StallSummary s = probe.Stop();  // each probe thread notes its late wake-up first
  ASSERT_EQ(realtime.load(), static_cast<int>(spinners.size()));
  EXPECT_EQ(s.pauses.size() + s.pauses_dropped, s.late_over_100us);
  int seen = 0;
  for (const HostPause& p : s.pauses) {
    if (p.late_ns >= kSpinNs / 2 && p.woke_ns >= start + kSpinNs / 2) {
      ++seen;
      EXPECT_LE(p.late_ns, end - start + 1000000) << "longer than the spinning";
      // Kept off its CPU by a higher-priority thread: runnable, so queued nearly all along.
      if (s.run_delay_known) {
        EXPECT_GE(p.queued_ns, p.late_ns / 2) << p.late_ns;
      }
    }
  }
  EXPECT_GE(seen, 1) << s.pauses.size() << " pauses kept, the longest " << s.late_max_us << " us";
}

TEST(StallProbe, RejectsABadPeriodOrPriority) {
  EXPECT_THROW(StallProbe(std::chrono::nanoseconds(0), 50), Error);
  EXPECT_THROW(StallProbe(std::chrono::milliseconds(1), 0), Error);
  EXPECT_THROW(StallProbe(std::chrono::milliseconds(1), 100), Error);
}

}  // namespace
}  // namespace imp::runtime
