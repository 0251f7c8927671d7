#pragma once
// How long this machine keeps real-time threads from running: the platform's share of any
// deadline miss (docs/qos.md, "Platform stalls").

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "runtime/miss_attribution.h"

namespace imp::runtime {

/// Lateness of the probe's wake-ups over its lifetime.
struct StallSummary {
  int cpus = 0;           ///< CPUs probed (one thread pinned to each)
  int realtime_cpus = 0;  ///< of which at SCHED_FIFO (else SCHED_OTHER, and worth less)
  std::uint64_t wakeups = 0;
  std::uint64_t late_over_100us = 0, late_over_1ms = 0, late_over_5ms = 0;
  double late_p50_us = 0, late_p99_us = 0;  ///< to the 10 us of the histogram
  double late_max_us = 0;
  /// Every wake-up late by more than 100 us (those late_over_100us counts), all CPUs, in no
  /// particular order (the first kPausesKept per CPU; the rest counted in pauses_dropped).
  std::vector<HostPause> pauses;
  std::uint64_t pauses_dropped = 0;
  /// Whether each thread could read its run delay (/proc/thread-self/schedstat): if not, every
  /// pause's queued_ns is 0.
  bool run_delay_known = false;
};

/// One SCHED_FIFO thread pinned to each online CPU sleeps `period` at a time (absolute
/// deadlines) and records how late each wake-up is. A real-time thread that wakes late by more
/// than a stream's deadline slack shows that the machine itself (another vCPU's host, an
/// interrupt storm) paused, so a deadline missed then is not the software's: on this project's
/// 2-vCPU rig such pauses of 1.5–4.7 ms come several times in 10 s. Costs one short wake-up
/// per period and CPU (and one 2 us read of its own schedstat: how much of a late wake-up it
/// spent queued). Preconditions: period > 0, priority 1..99.
class StallProbe {
 public:
  StallProbe(std::chrono::nanoseconds period, int priority);
  ~StallProbe();
  StallProbe(const StallProbe&) = delete;
  StallProbe& operator=(const StallProbe&) = delete;

  /// Stops the threads (once) and returns what they saw.
  StallSummary Stop();

 private:
  static constexpr std::uint64_t kPauseFloorNs = 100000;  // below: scheduling noise
  static constexpr std::size_t kPausesKept = 1 << 16;     // 1 MiB per CPU, reserved up front
  static constexpr int kBucketNs = 10000;                 // histogram: 10 us buckets up to 50 ms
  static constexpr int kBuckets = 5000;
  struct PerCpu {
    std::vector<std::uint32_t> buckets = std::vector<std::uint32_t>(kBuckets + 1, 0);
    std::uint64_t wakeups = 0, over_100us = 0, over_1ms = 0, over_5ms = 0, max_ns = 0;
    std::vector<HostPause> pauses;
    std::uint64_t pauses_dropped = 0;
    bool realtime = false, run_delay_known = false;
  };
  void Probe(PerCpu* mine, int cpu);

  const std::int64_t period_ns_;
  const int priority_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable ready_;
  int reported_ = 0;  // guarded by mutex_ until the constructor returns
  std::vector<PerCpu> per_cpu_;
  std::vector<std::thread> threads_;
  bool stopped_ = false;
  StallSummary summary_;
};

}  // namespace imp::runtime
