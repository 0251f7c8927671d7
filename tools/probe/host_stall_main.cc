// imp_host_stall: a host pause on demand, for the stall-recovery tests (docs/qos.md, "Stalls").
// One SCHED_FIFO thread pinned to each allowed CPU spins until the same instant, all of them
// holding their CPUs over a common T ms, so that no thread of a lower priority (the control
// processes run at 50) runs meanwhile:
// what a hypervisor's or an SMI's pause looks like to the processes. Prints one JSON line with
// how long the CPUs were actually held.

#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "imp/cli/app.h"
#include "imp/json/json.h"
#include "runtime/cli.h"
#include "runtime/cpus.h"
#include "runtime/periodic_clock.h"

namespace {

constexpr const char* kDescription =
    "imp_host_stall: holds every CPU with a SCHED_FIFO busy thread for T ms (a host pause).\n"
    "Prints one JSON line: cpus held, priority, requested and held time [ms].";

// Pins the calling thread to `cpu` at SCHED_FIFO `priority`; true if it got the class.
bool TakeCpu(int cpu, int priority) {
  imp::runtime::PinThisThreadTo(cpu);
  sched_param param{};
  param.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0;
}

int Stall(double ms, int priority) {
  const std::vector<int> cpus = imp::runtime::AllowedCpus();
  if (cpus.empty()) {
    std::fprintf(stderr, "imp_host_stall: cannot read this process's CPUs\n");
    return 1;
  }
  // Every CPU is held over one common window: a helper thread takes each CPU but the last and
  // spins there; once all of them run, this thread (on the last CPU, the only one left to it)
  // fixes the window's end, takes that CPU too and spins until then.
  const auto hold_ns = static_cast<std::uint64_t>(ms * 1e6);
  std::atomic<int> started{0}, realtime{0};
  std::atomic<std::uint64_t> until_ns{0};
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i + 1 < cpus.size(); ++i) {
    threads.emplace_back([&, cpu = cpus[i]] {
      realtime += TakeCpu(cpu, priority);
      ++started;
      while (until_ns.load() == 0 || imp::runtime::MonotonicNs() < until_ns.load()) {
      }
    });
  }
  while (started.load() + 1 < static_cast<int>(cpus.size())) std::this_thread::yield();
  const std::uint64_t from_ns = imp::runtime::MonotonicNs();
  until_ns = from_ns + hold_ns;
  realtime += TakeCpu(cpus.back(), priority);
  while (imp::runtime::MonotonicNs() < until_ns.load()) {
  }
  const std::uint64_t ended_ns = imp::runtime::MonotonicNs();
  for (std::thread& t : threads) t.join();
  imp::Json j;
  j["cpus"] = cpus.size();
  j["sched_fifo_cpus"] = realtime.load();
  j["priority"] = priority;
  j["requested_ms"] = ms;
  j["held_ms"] = static_cast<double>(ended_ns - from_ns) / 1e6;
  std::printf("%s\n", imp::DumpJson(j).c_str());
  return realtime.load() == static_cast<int>(cpus.size()) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  double ms = 30;
  int priority = 99;
  const auto app = imp::cli::MakeApp("imp_host_stall", kDescription);
  app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app->add_option("--ms", ms, "how long to hold the CPUs [ms] (default 30)")
      ->check(imp::runtime::NumberIn(0.1, 500));
  app->add_option("--priority", priority,
                  "SCHED_FIFO priority, above the control processes' 50 (default 99)")
      ->check(imp::runtime::IntIn(51, 99));
  const int parsed = imp::cli::Parse(*app, argc, argv);
  if (parsed >= 0) return parsed;
  return Stall(ms, priority);
}
