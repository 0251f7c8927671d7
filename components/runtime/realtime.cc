#include "runtime/realtime.h"

#include <dirent.h>
#include <sched.h>
#include <sys/mman.h>

#include <cstdlib>
#include <set>

namespace imp::runtime {
namespace {

// The process's thread ids now (/proc/self/task).
std::set<pid_t> ThreadIds() {
  std::set<pid_t> ids;
  if (DIR* dir = opendir("/proc/self/task")) {
    while (const dirent* e = readdir(dir)) {
      if (e->d_name[0] != '.') ids.insert(static_cast<pid_t>(std::atoi(e->d_name)));
    }
    closedir(dir);
  }
  return ids;
}

}  // namespace

std::string MakeProcessRealtime(int priority) {
  const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  sched_param p{};
  p.sched_priority = priority;
  bool fifo = true;
  // Again until a pass finds no new thread: one may be starting while the last pass ran.
  std::set<pid_t> seen;
  for (int pass = 0; pass < 4; ++pass) {
    bool found = false;
    for (const pid_t tid : ThreadIds()) {
      if (!seen.insert(tid).second) continue;
      found = true;
      const int policy = sched_getscheduler(tid);
      if (policy < 0 || (policy & ~SCHED_RESET_ON_FORK) != SCHED_OTHER) continue;  // gone, or kept
      fifo = sched_setscheduler(tid, SCHED_FIFO, &p) == 0 && fifo;
    }
    if (!found) break;
  }
  if (fifo && locked) return "";
  if (!fifo && !locked) return "SCHED_FIFO and mlockall not permitted";
  return fifo ? "mlockall not permitted" : "SCHED_FIFO not permitted";
}

}  // namespace imp::runtime
