#include "runtime/realtime.h"

#include <sched.h>
#include <sys/mman.h>

namespace imp::runtime {

std::string MakeProcessRealtime(int priority) {
  const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  sched_param p{};
  p.sched_priority = priority;
  const bool fifo = sched_setscheduler(0, SCHED_FIFO, &p) == 0;  // this thread
  if (fifo && locked) return "";
  if (!fifo && !locked) return "SCHED_FIFO and mlockall not permitted";
  return fifo ? "mlockall not permitted" : "SCHED_FIFO not permitted";
}

}  // namespace imp::runtime
