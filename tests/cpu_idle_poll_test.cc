// The platform helpers of wall-clock runs: CpuIdlePoller (one SCHED_IDLE thread per CPU this
// process may run on, gone when destroyed) and StallProbe (one SCHED_FIFO thread per CPU that
// counts its own late wake-ups).

#include "runtime/cpu_idle_poll.h"

#include <dirent.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/types.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "imp/error.h"
#include "runtime/stall_probe.h"

namespace imp::runtime {
namespace {

// Threads of this process by scheduling policy.
int ThreadsWithPolicy(int policy) {
  int n = 0;
  DIR* dir = opendir("/proc/self/task");
  if (dir == nullptr) return -1;
  while (dirent* e = readdir(dir)) {
    if (e->d_name[0] == '.') continue;
    const pid_t tid = static_cast<pid_t>(std::atoi(e->d_name));
    if (sched_getscheduler(tid) == policy) ++n;
  }
  closedir(dir);
  return n;
}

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

TEST(StallProbe, RejectsABadPeriodOrPriority) {
  EXPECT_THROW(StallProbe(std::chrono::nanoseconds(0), 50), Error);
  EXPECT_THROW(StallProbe(std::chrono::milliseconds(1), 0), Error);
  EXPECT_THROW(StallProbe(std::chrono::milliseconds(1), 100), Error);
}

}  // namespace
}  // namespace imp::runtime
