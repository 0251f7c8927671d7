// CpuIdlePoller: one SCHED_IDLE thread per CPU this process may run on, gone when destroyed.

#include "runtime/cpu_idle_poll.h"

#include <dirent.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/types.h>

#include <cstdlib>
#include <string>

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
  EXPECT_EQ(ThreadsWithPolicy(SCHED_IDLE), 0);  // joined
}

}  // namespace
}  // namespace imp::runtime
