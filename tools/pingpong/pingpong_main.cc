// imp_dds_pingpong: the middleware's own round trip, as the floor under the system's loop
// latency (docs/qos.md, "The floor"). One process pings at the wall clock's rate from a
// SCHED_FIFO thread, a second one (started by the first) echoes from the middleware's receive
// thread; both on one vendor's API with the system's message types and periodic QoS, nothing of
// this project's transport in between. Prints one JSON line: round trips [us] measured as
// joint_io measures its loop (JointState written → the answer seen by the waiting thread), and
// misses (no answer within 80 % of the period, joint_io's rule).

#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "imp/cli/app.h"
#include "imp/json/json.h"
#include "pingpong/ping_link.h"
#include "runtime/cli.h"
#include "runtime/cpu_idle_poll.h"
#include "runtime/latency_stats.h"
#include "runtime/periodic_clock.h"
#include "runtime/realtime.h"
#include "runtime/stop_signal.h"

namespace imp::pingpong {
namespace {

constexpr const char* kDescription =
    "imp_dds_pingpong: JointState out and JointCommand back on one DDS vendor's own API\n"
    "(loopback, the wall clock's periodic QoS), at the control rate; the floor under the\n"
    "system's loop latency. Prints one JSON line.";

struct Options {
  std::string vendor = "fastdds";
  std::string role = "ping";
  double rate_hz = 400;
  double seconds = 10;
  int domain = 149;
  int priority = 50;  // the control processes' SCHED_FIFO priority (runtime/process.h)
  std::string idle_poll = "on";
};

std::unique_ptr<PingLink> MakeLink(const Options& o, Side side, OnArrival on_arrival) {
  PeriodicQos qos;
  qos.period = std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / o.rate_hz));
  return o.vendor == "cyclone" ? MakeCycloneLink(o.domain, side, qos, std::move(on_arrival))
                               : MakeFastDdsLink(o.domain, side, qos, std::move(on_arrival));
}

// Answers every JointState from the middleware's thread until SIGTERM (also sent when the
// pinger dies: the parent-death signal) or twice the run's length.
int Echo(const Options& o) {
  runtime::StopSignal stop;
  std::atomic<PingLink*> link{nullptr};
  std::unique_ptr<PingLink> owned =
      MakeLink(o, Side::kEcho, [&link](std::uint64_t seq, std::uint64_t stamp_ns) {
        if (PingLink* l = link.load()) l->Send(seq, stamp_ns);
      });
  link = owned.get();
  stop.WaitFor(std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(2 * o.seconds + 30)));
  link = nullptr;
  return 0;
}

pid_t StartEcho(const Options& o) {
  std::vector<std::string> args = {"imp_dds_pingpong",
                                   "--role",
                                   "echo",
                                   "--vendor",
                                   o.vendor,
                                   "--rate",
                                   std::to_string(o.rate_hz),
                                   "--seconds",
                                   std::to_string(o.seconds),
                                   "--domain",
                                   std::to_string(o.domain),
                                   "--priority",
                                   std::to_string(o.priority)};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("cannot start the echo process");
  }
  return pid;
}

// The answers the waiting thread has seen.
struct Answers {
  std::mutex mutex;
  std::condition_variable arrived;
  std::uint64_t seq = 0;
};

int Ping(const Options& o) {
  std::unique_ptr<runtime::CpuIdlePoller> poller;
  if (o.idle_poll == "on") poller = std::make_unique<runtime::CpuIdlePoller>();
  const pid_t echo = StartEcho(o);
  struct Reap {
    pid_t pid;
    ~Reap() {
      kill(pid, SIGTERM);
      int status = 0;
      waitpid(pid, &status, 0);
    }
  } reap{echo};

  Answers answers;
  std::unique_ptr<PingLink> link =
      MakeLink(o, Side::kPing, [&answers](std::uint64_t seq, std::uint64_t /*stamp_ns*/) {
        {
          std::lock_guard<std::mutex> lock(answers.mutex);
          if (seq > answers.seq) answers.seq = seq;
        }
        answers.arrived.notify_all();
      });
  const auto period = std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / o.rate_hz));
  const auto wait = period * 8 / 10;
  runtime::PeriodicClock clock(static_cast<std::uint64_t>(period.count()));
  // Discovery, then one answered ping: both directions matched.
  std::uint64_t seq = 0;
  const std::uint64_t give_up_ns = runtime::MonotonicNs() + 20'000'000'000ULL;
  for (;;) {
    if (runtime::MonotonicNs() > give_up_ns) {
      std::fprintf(stderr, "imp_dds_pingpong: %s: no echo within 20 s\n", o.vendor.c_str());
      return 1;
    }
    clock.WaitNext();
    if (!link->Matched()) continue;
    link->Send(++seq, runtime::MonotonicNs());
    std::unique_lock<std::mutex> lock(answers.mutex);
    if (answers.arrived.wait_for(lock, wait, [&] { return answers.seq == seq; })) break;
  }
  const auto cycles = static_cast<std::uint64_t>(o.rate_hz * o.seconds);
  runtime::LatencyStats rtt(cycles);
  std::uint64_t misses = 0;
  clock = runtime::PeriodicClock(static_cast<std::uint64_t>(period.count()));
  for (std::uint64_t i = 0; i < cycles; ++i) {
    clock.WaitNext();
    const std::uint64_t stamp = runtime::MonotonicNs();
    link->Send(++seq, stamp);
    std::unique_lock<std::mutex> lock(answers.mutex);
    if (answers.arrived.wait_for(lock, wait, [&] { return answers.seq >= seq; })) {
      rtt.Add(static_cast<double>(runtime::MonotonicNs() - stamp) / 1e3);
    } else {
      ++misses;
    }
  }
  const runtime::LatencySummary s = rtt.Summary();
  Json j;
  j["vendor"] = o.vendor;
  j["rate_hz"] = o.rate_hz;
  j["idle_poll"] = o.idle_poll == "on";
  j["cycles"] = cycles;
  j["misses"] = misses;
  j["overruns"] = clock.overruns();
  j["rtt_p50_us"] = s.p50_us;
  j["rtt_p99_us"] = s.p99_us;
  j["rtt_max_us"] = s.max_us;
  std::printf("%s\n", DumpJson(j).c_str());
  return 0;
}

int Run(const Options& o) {
  if (o.priority > 0) runtime::MakeProcessRealtime(o.priority);  // its threads inherit it
  if (o.role == "echo") {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    return Echo(o);
  }
  return Ping(o);
}

}  // namespace
}  // namespace imp::pingpong

int main(int argc, char** argv) {
  imp::pingpong::Options o;
  const auto app = imp::cli::MakeApp("imp_dds_pingpong", imp::pingpong::kDescription);
  app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app->add_option("--vendor", o.vendor, "fastdds (default) or cyclone")
      ->check(CLI::IsMember({"fastdds", "cyclone"}));
  app->add_option("--rate", o.rate_hz, "pings per second (default 400: h = 2.5 ms)")
      ->check(imp::runtime::NumberIn(1, 20000));
  app->add_option("--seconds", o.seconds, "how long to measure (default 10)")
      ->check(imp::runtime::NumberIn(0.1, 3600));
  app->add_option("--domain", o.domain, "DDS domain id (default 149)")
      ->check(imp::runtime::IntIn(0, 230));
  app->add_option("--priority", o.priority,
                  "SCHED_FIFO priority of both processes, 0: none (default 50, as the system)")
      ->check(imp::runtime::IntIn(0, 99));
  app->add_option("--idle-poll", o.idle_poll,
                  "on (default, as imp_run): keep the CPUs out of their idle halt")
      ->check(imp::runtime::OnOff());
  app->add_option("--role", o.role, "ping (default) or echo (started by the pinger)")
      ->check(CLI::IsMember({"ping", "echo"}));
  const int parsed = imp::cli::Parse(*app, argc, argv);
  if (parsed >= 0) return parsed;
  try {
    return imp::pingpong::Run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imp_dds_pingpong: %s\n", e.what());
    return 1;
  }
}
