#include "runtime/cpu_idle_poll.h"

#include <pthread.h>
#include <sched.h>

#include <mutex>

#include "runtime/cpus.h"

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
  int started = 0;
  for (const int cpu : AllowedCpus()) {
    ++started;
    threads_.emplace_back([this, cpu] {
      PinThisThreadTo(cpu);
      sched_param p{};  // SCHED_IDLE: below every normal and real-time thread
      const bool idle = pthread_setschedparam(pthread_self(), SCHED_IDLE, &p) == 0;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++reported_;
        if (idle) ++spinning_;
      }
      ready_.notify_all();
      if (!idle) return;  // never spin above it
      while (!stop_.load(std::memory_order_relaxed)) CpuRelax();
    });
  }
  // Returns once every thread runs at SCHED_IDLE (or has given up), so cpus() is exact.
  std::unique_lock<std::mutex> lock(mutex_);
  ready_.wait(lock, [&] { return reported_ == started; });
}

CpuIdlePoller::~CpuIdlePoller() {
  stop_.store(true, std::memory_order_relaxed);
  for (std::thread& t : threads_) t.join();
}

}  // namespace imp::runtime
