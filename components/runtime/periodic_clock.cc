#include "runtime/periodic_clock.h"

#include <cerrno>

namespace imp::runtime {
namespace {

timespec ToTimespec(std::uint64_t ns) {
  timespec t;
  t.tv_sec = static_cast<time_t>(ns / 1000000000ULL);
  t.tv_nsec = static_cast<long>(ns % 1000000000ULL);
  return t;
}

}  // namespace

std::uint64_t MonotonicNs() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::uint64_t>(t.tv_sec) * 1000000000ULL +
         static_cast<std::uint64_t>(t.tv_nsec);
}

std::uint64_t RealtimeNs() {
  timespec t;
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<std::uint64_t>(t.tv_sec) * 1000000000ULL +
         static_cast<std::uint64_t>(t.tv_nsec);
}

PeriodicClock::PeriodicClock(std::uint64_t period_ns)
    : period_ns_(period_ns), next_ns_(MonotonicNs() + period_ns) {}

bool PeriodicClock::WaitNext() {
  const std::uint64_t now = MonotonicNs();
  if (now > next_ns_ + period_ns_ / 2) {             // more than half a period late: skip, re-phase
    overruns_ += (now - next_ns_) / period_ns_ + 1;  // every boundary that passed unserved
    next_ns_ = now + period_ns_;
    return false;
  }
  const timespec wake = ToTimespec(next_ns_);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr) == EINTR) {
  }
  next_ns_ += period_ns_;
  return true;
}

}  // namespace imp::runtime
