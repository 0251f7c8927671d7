#include "runtime/cpu_idle_poll.h"

#include <pthread.h>
#include <sched.h>

namespace imp::runtime {
namespace {

inline void CpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

}  // namespace

CpuIdlePoller::CpuIdlePoller() {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof(allowed), &allowed) != 0) return;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (!CPU_ISSET(cpu, &allowed)) continue;
    threads_.emplace_back([this, cpu] {
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(cpu, &one);
      pthread_setaffinity_np(pthread_self(), sizeof(one), &one);
      sched_param p{};  // SCHED_IDLE: below every normal and real-time thread
      if (pthread_setschedparam(pthread_self(), SCHED_IDLE, &p) != 0)
        return;  // never spin above it
      while (!stop_.load(std::memory_order_relaxed)) CpuRelax();
    });
  }
}

CpuIdlePoller::~CpuIdlePoller() {
  stop_.store(true, std::memory_order_relaxed);
  for (std::thread& t : threads_) t.join();
}

}  // namespace imp::runtime
