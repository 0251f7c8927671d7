#include "runtime/stall_probe.h"

#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>

#include "imp/error.h"
#include "runtime/cpus.h"
#include "runtime/periodic_clock.h"

namespace imp::runtime {
namespace {

// The calling thread's run delay so far [ns]: time spent runnable but waiting for a CPU, the
// second field of /proc/thread-self/schedstat (read through `fd`, open on it); 0 if unreadable.
std::uint64_t RunDelayNs(int fd) {
  char text[96];
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  if (n <= 0) return 0;
  text[n] = '\0';
  char* end = nullptr;
  std::strtoull(text, &end, 10);  // time on the CPU
  return std::strtoull(end, nullptr, 10);
}

}  // namespace

StallProbe::StallProbe(std::chrono::nanoseconds period, int priority)
    : period_ns_(period.count()), priority_(priority) {
  if (period_ns_ <= 0) throw Error("StallProbe: the period must be > 0");
  if (priority < 1 || priority > 99) throw Error("StallProbe: priority must be in 1..99");
  const std::vector<int> cpus = AllowedCpus();
  per_cpu_.resize(cpus.size());  // before any thread: they keep pointers into it
  for (PerCpu& c : per_cpu_) c.pauses.reserve(kPausesKept);
  for (std::size_t i = 0; i < cpus.size(); ++i) {
    threads_.emplace_back([this, i, cpu = cpus[i]] { Probe(&per_cpu_[i], cpu); });
  }
  // Returns once every thread has its CPU and priority: the probe covers what follows.
  std::unique_lock<std::mutex> lock(mutex_);
  ready_.wait(lock, [&] { return reported_ == static_cast<int>(cpus.size()); });
}

StallProbe::~StallProbe() { Stop(); }

void StallProbe::Probe(PerCpu* mine, int cpu) {
  PinThisThreadTo(cpu);
  sched_param p{};
  p.sched_priority = priority_;
  mine->realtime = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++reported_;
  }
  ready_.notify_all();
  const int schedstat = open("/proc/thread-self/schedstat", O_RDONLY | O_CLOEXEC);
  mine->run_delay_known = schedstat >= 0;
  std::uint64_t run_delay = schedstat >= 0 ? RunDelayNs(schedstat) : 0;
  std::uint64_t next = MonotonicNs() + static_cast<std::uint64_t>(period_ns_);
  while (!stop_.load(std::memory_order_relaxed)) {
    const timespec t{static_cast<time_t>(next / 1000000000ULL),
                     static_cast<long>(next % 1000000000ULL)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) != 0) {
    }
    const std::uint64_t now = MonotonicNs();
    const std::uint64_t late = now - next;
    // Asleep in between, so the delay added since the last wake-up is this wake-up's own wait.
    const std::uint64_t run_delay_now = schedstat >= 0 ? RunDelayNs(schedstat) : 0;
    const std::uint64_t queued = run_delay_now > run_delay ? run_delay_now - run_delay : 0;
    run_delay = run_delay_now;
    ++mine->wakeups;
    ++mine->buckets[std::min<std::uint64_t>(late / kBucketNs, kBuckets)];
    mine->over_100us += late > 100000 ? 1 : 0;
    mine->over_1ms += late > 1000000 ? 1 : 0;
    mine->over_5ms += late > 5000000 ? 1 : 0;
    mine->max_ns = std::max(mine->max_ns, late);
    if (late > kPauseFloorNs) {  // the wake-ups late_over_100us counts
      if (mine->pauses.size() < kPausesKept) {
        mine->pauses.push_back({now, late, queued});
      } else {
        ++mine->pauses_dropped;
      }
    }
    next = std::max(next + static_cast<std::uint64_t>(period_ns_), now + 1);  // no catch-up burst
  }
  if (schedstat >= 0) close(schedstat);
}

StallSummary StallProbe::Stop() {
  if (stopped_) return summary_;
  stopped_ = true;
  stop_.store(true, std::memory_order_relaxed);
  for (std::thread& t : threads_) t.join();
  StallSummary s;
  s.run_delay_known = !per_cpu_.empty();
  std::vector<std::uint64_t> buckets(kBuckets + 1, 0);
  std::uint64_t max_ns = 0;
  for (const PerCpu& c : per_cpu_) {
    ++s.cpus;
    s.realtime_cpus += c.realtime ? 1 : 0;
    s.wakeups += c.wakeups;
    s.late_over_100us += c.over_100us;
    s.late_over_1ms += c.over_1ms;
    s.late_over_5ms += c.over_5ms;
    max_ns = std::max(max_ns, c.max_ns);
    for (int b = 0; b <= kBuckets; ++b) buckets[b] += c.buckets[b];
    s.pauses.insert(s.pauses.end(), c.pauses.begin(), c.pauses.end());
    s.pauses_dropped += c.pauses_dropped;
    s.run_delay_known = s.run_delay_known && c.run_delay_known;
  }
  const auto quantile_us = [&](double q) {  // upper edge of the bucket holding quantile q
    const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(s.wakeups));
    std::uint64_t seen = 0;
    for (int b = 0; b <= kBuckets; ++b) {
      seen += buckets[b];
      if (seen > rank) return (b + 1) * kBucketNs / 1e3;
    }
    return kBuckets * kBucketNs / 1e3;
  };
  if (s.wakeups > 0) {
    s.late_p50_us = quantile_us(0.5);
    s.late_p99_us = quantile_us(0.99);
  }
  s.late_max_us = static_cast<double>(max_ns) / 1e3;
  summary_ = s;
  return s;
}

}  // namespace imp::runtime
