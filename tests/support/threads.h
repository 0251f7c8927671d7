#pragma once
// This process's threads and their scheduling policies, read from /proc/self/task: what the
// real-time tests assert about the middleware's threads and the idle poller's.

#include <dirent.h>
#include <sched.h>

#include <cstdlib>
#include <map>

namespace imp::test {

/// The scheduling policy (SCHED_OTHER, SCHED_FIFO, SCHED_IDLE, ...) of each of this process's
/// threads, by thread id.
inline std::map<int, int> ThreadPolicies() {
  std::map<int, int> policies;
  DIR* dir = opendir("/proc/self/task");
  while (const dirent* e = dir ? readdir(dir) : nullptr) {
    if (e->d_name[0] == '.') continue;
    const int tid = std::atoi(e->d_name);
    const int policy = sched_getscheduler(tid);
    if (policy >= 0) policies[tid] = policy & ~SCHED_RESET_ON_FORK;  // < 0: it just ended
  }
  if (dir) closedir(dir);
  return policies;
}

/// How many of `policies` are `policy`.
inline int CountPolicy(const std::map<int, int>& policies, int policy) {
  int n = 0;
  for (const auto& [tid, p] : policies) n += p == policy ? 1 : 0;
  return n;
}

/// How many of this process's threads have `policy` now.
inline int ThreadsWithPolicy(int policy) { return CountPolicy(ThreadPolicies(), policy); }

}  // namespace imp::test
