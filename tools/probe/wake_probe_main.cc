// imp_wake_probe: how late this machine wakes a real-time thread. A SCHED_FIFO thread sleeps
// 0.5 ms at a time (absolute deadlines) and records how late each wake-up is; the figures are
// the platform's share of any deadline miss (docs/qos.md). Optionally with the idle poll on.

#include <sched.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "imp/error.h"
#include "runtime/cli.h"
#include "runtime/cpu_idle_poll.h"
#include "runtime/periodic_clock.h"

namespace {

constexpr const char* kUsage =
    "usage: imp_wake_probe [--seconds S] [--priority P] [--idle-poll on|off]\n"
    "  --seconds S      how long to probe (default 10)\n"
    "  --priority P     SCHED_FIFO priority of the probe thread, 1..99 (default 99)\n"
    "  --idle-poll      keep the CPUs out of their idle halt meanwhile (default off)\n"
    "Prints one JSON line: wake-ups, late by more than 0.1/1/5 ms, p50/p99/max lateness [us].\n";

int Probe(double seconds, int priority, bool idle_poll) {
  sched_param p{};
  p.sched_priority = priority;
  const bool fifo = sched_setscheduler(0, SCHED_FIFO, &p) == 0;
  std::unique_ptr<imp::runtime::CpuIdlePoller> poller;
  if (idle_poll) poller = std::make_unique<imp::runtime::CpuIdlePoller>();
  constexpr std::uint64_t kPeriodNs = 500000;
  std::vector<double> late_us;
  late_us.reserve(static_cast<std::size_t>(seconds * 2100));
  const std::uint64_t start = imp::runtime::MonotonicNs();
  const auto end = start + static_cast<std::uint64_t>(seconds * 1e9);
  std::uint64_t next = start + kPeriodNs;
  while (next < end) {
    timespec t{static_cast<time_t>(next / 1000000000ULL), static_cast<long>(next % 1000000000ULL)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) != 0) {
    }
    const std::uint64_t now = imp::runtime::MonotonicNs();
    late_us.push_back(static_cast<double>(now - next) / 1e3);
    next = std::max(next + kPeriodNs, now + 1);  // after a long stall: no burst of catch-ups
  }
  std::vector<double> sorted = late_us;
  std::sort(sorted.begin(), sorted.end());
  const auto count_over = [&](double us) {
    return std::count_if(sorted.begin(), sorted.end(), [&](double v) { return v > us; });
  };
  const auto pct = [&](double q) {
    return sorted.empty() ? 0.0 : sorted[static_cast<std::size_t>(q * (sorted.size() - 1))];
  };
  std::printf(
      "{\"seconds\":%.1f,\"sched_fifo\":%s,\"idle_poll_cpus\":%d,\"wakeups\":%zu,\"late_over_0_"
      "1ms\":"
      "%ld,\"late_over_1ms\":%ld,\"late_over_5ms\":%ld,\"late_p50_us\":%.1f,\"late_p99_us\":%.1f,"
      "\"late_max_us\":%.1f}\n",
      seconds, fifo ? "true" : "false", poller ? poller->cpus() : 0, sorted.size(),
      static_cast<long>(count_over(100)), static_cast<long>(count_over(1000)),
      static_cast<long>(count_over(5000)), pct(0.5), pct(0.99),
      sorted.empty() ? 0.0 : sorted.back());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10;
  int priority = 99;
  bool idle_poll = false;
  try {
    const bool run = imp::runtime::ForEachOption(
        argc, argv, kUsage, [&](const std::string& a, const std::string& v) {
          if (a == "--seconds") {
            seconds = imp::runtime::ParseDoubleOption("--seconds", v, 0.1, 3600);
          } else if (a == "--priority") {
            priority = static_cast<int>(imp::runtime::ParseIntOption("--priority", v, 1, 99));
          } else if (a == "--idle-poll") {
            idle_poll = imp::runtime::ParseOnOffOption("--idle-poll", v);
          } else {
            throw imp::Error("unknown option '" + a + "'");
          }
        });
    if (!run) return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imp_wake_probe: %s\n%s", e.what(), kUsage);
    return 2;
  }
  return Probe(seconds, priority, idle_poll);
}
