// imp_wake_probe: how late this machine wakes a real-time thread. A SCHED_FIFO thread on each
// CPU sleeps 0.5 ms at a time (absolute deadlines) and records how late each wake-up is
// (runtime::StallProbe); the figures are the platform's share of any deadline miss
// (docs/qos.md). Optionally with the idle poll on.

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "imp/cli/app.h"
#include "runtime/cli.h"
#include "runtime/cpu_idle_poll.h"
#include "runtime/stall_probe.h"

namespace {

constexpr const char* kDescription =
    "imp_wake_probe: how late this machine wakes a real-time thread. Prints one JSON line:\n"
    "wake-ups, late by more than 0.1/1/5 ms, p50/p99/max lateness [us].";

int Probe(double seconds, int priority, bool idle_poll) {
  std::unique_ptr<imp::runtime::CpuIdlePoller> poller;
  if (idle_poll) poller = std::make_unique<imp::runtime::CpuIdlePoller>();
  imp::runtime::StallProbe probe(std::chrono::microseconds(500), priority);
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));  // the measuring time
  const imp::runtime::StallSummary s = probe.Stop();
  std::printf(
      "{\"seconds\":%.1f,\"cpus\":%d,\"sched_fifo\":%s,\"idle_poll_cpus\":%d,\"wakeups\":%llu,"
      "\"late_over_0_1ms\":%llu,\"late_over_1ms\":%llu,\"late_over_5ms\":%llu,"
      "\"late_p50_us\":%.1f,\"late_p99_us\":%.1f,\"late_max_us\":%.1f}\n",
      seconds, s.cpus, s.realtime_cpus == s.cpus ? "true" : "false", poller ? poller->cpus() : 0,
      static_cast<unsigned long long>(s.wakeups),
      static_cast<unsigned long long>(s.late_over_100us),
      static_cast<unsigned long long>(s.late_over_1ms),
      static_cast<unsigned long long>(s.late_over_5ms), s.late_p50_us, s.late_p99_us,
      s.late_max_us);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10;
  int priority = 99;
  std::string idle_poll = "off";
  const auto app = imp::cli::MakeApp("imp_wake_probe", kDescription);
  app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app->add_option("--seconds", seconds, "how long to probe (default 10)")
      ->check(imp::runtime::NumberIn(0.1, 3600));
  app->add_option("--priority", priority,
                  "SCHED_FIFO priority of the probe threads, 1..99 (default 99)")
      ->check(imp::runtime::IntIn(1, 99));
  app->add_option("--idle-poll", idle_poll,
                  "on: keep the CPUs out of their idle halt meanwhile (default off)")
      ->check(imp::runtime::OnOff());
  const int parsed = imp::cli::Parse(*app, argc, argv);
  if (parsed >= 0) return parsed;
  return Probe(seconds, priority, idle_poll == "on");
}
