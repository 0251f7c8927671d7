#pragma once
// The one loop every process runs: it owns how a cycle is triggered — lockstep (once every
// input of step k is in), wall on arrival (on the middleware thread that delivers the
// triggering sample) or wall periodic (an absolute-time clock at h) — publishes Diagnostics
// through the Component between cycles and returns on the stop signal. A process main
// declares its inputs (CycleInput) and writers, builds its pure cycle and hands both here.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>

#include "runtime/component.h"
#include "runtime/mailbox.h"
#include "runtime/periodic_clock.h"

namespace imp::runtime {

/// A DDS reader whose newest samples wait in a Mailbox for the cycle: the newest, and in
/// lockstep the one of the step being run among the last contract::kStepsAhead + 1 (an input
/// published ahead, such as the CartesianSetpoint); in wall mode a hook may run the cycle on
/// the thread that delivers it (CycleDriver::RunOnArrival).
template <class T>
class CycleInput {
 public:
  using Box = Mailbox<T, contract::kStepsAhead + 1>;

  CycleInput(ProcessContext& ctx, Notifier& notifier, const char* topic,
             const contract::TopicQos& qos)
      : topic_(topic),
        box_(&notifier),
        reader_(ctx.participant->template CreateReader<T>(topic, qos, [this](const T& m) {
          box_.Put(m);
          std::lock_guard<std::mutex> lock(hook_mutex_);
          if (hook_) hook_(m);
        })) {}

  Box& box() { return box_; }
  const char* topic() const { return topic_; }
  std::uint64_t taken = 0;  ///< Samples judged by CycleDriver::AwaitAnswer (wall).
  transport::Reader<T>& reader() { return reader_; }
  /// Runs `hook` after each arrival, on the middleware thread; empty: none.
  void OnArrival(std::function<void(const T&)> hook) {
    std::lock_guard<std::mutex> lock(hook_mutex_);
    hook_ = std::move(hook);
  }

 private:
  std::mutex hook_mutex_;
  std::function<void(const T&)> hook_;
  const char* topic_;
  Box box_;
  transport::Reader<T> reader_;  // last member: no callback outlives the others
};

class CycleDriver {
 public:
  CycleDriver(ProcessContext& ctx, Component& component, Notifier& notifier)
      : ctx_(ctx), component_(component), notifier_(notifier) {}

  bool lockstep() const { return ctx_.options.clock == contract::ClockMode::kLockstep; }

  /// Runs `cycle(trigger_sample, Arrived<U>...)` for each sample of `trigger`. Lockstep: on
  /// this thread, for each step in turn (header.seq: the newest trigger's first, then one
  /// after another, none skipped) once the trigger's sample and every other input's of that
  /// step are in, each found among the input's last contract::kStepsAhead + 1 samples (an
  /// input written ahead may hold the next step's already; a trigger's next sample may come
  /// before this thread has run the step before). Wall: on the middleware thread that delivers
  /// the trigger sample (two thread wake-ups fewer on the latency path), with the newest of
  /// each other input; no cycle until each has one. Returns 0 on the stop signal; 1 if a
  /// lockstep input's sample of a step can never come (a later one is in: it ran further
  /// ahead than its mailbox holds, or skipped one), which is logged and ends the loop instead
  /// of a hang.
  template <class Cycle, class T, class... U>
  [[nodiscard]] int RunOnInputs(Cycle&& cycle, CycleInput<T>& trigger, CycleInput<U>&... others) {
    T t{};
    std::tuple<Arrived<U>...> o;
    const auto run = [&] { std::apply([&](const Arrived<U>&... a) { cycle(t, a...); }, o); };
    if (!lockstep()) {
      RunOnArrival(trigger, [&](const T& m) {
        {
          std::lock_guard<std::mutex> lock(notifier_.mutex());
          if (!(others.box().LatestLocked() && ...)) return;
          o = std::tuple<Arrived<U>...>{
              Arrived<U>{*others.box().LatestLocked(), others.box().ArrivalLocked()}...};
        }
        t = m;
        component_.StartCounting();
        run();
      });
      return 0;
    }
    std::optional<std::uint64_t> next;  // the step to run (the first: the newest trigger's)
    std::string missed;                 // the input whose sample of a step will never come
    Arrived<T> trigger_in;
    const auto find = [&](auto& input, std::uint64_t seq, auto* into) {
      const StepLookup found = input.box().FindStepLocked(seq, into);
      if (found == StepLookup::kMissed) {
        missed = std::string(input.topic()) + ": the sample of step " + std::to_string(seq) +
                 " never came, step " + std::to_string(input.box().LatestLocked()->header.seq) +
                 "'s is in (the mailbox holds the last " + std::to_string(input.box().kDepth) + ")";
      }
      return found == StepLookup::kFound;
    };
    const auto step_complete = [&] {
      if (ctx_.stop->requested() || !trigger.box().LatestLocked()) return false;
      const std::uint64_t seq = next ? *next : trigger.box().LatestLocked()->header.seq;
      // Every step in turn, none skipped: a trigger's sample may wait while the next arrives.
      const bool all =
          find(trigger, seq, &trigger_in) &&
          std::apply([&](Arrived<U>&... a) { return (find(others, seq, &a) && ...); }, o);
      if (!missed.empty()) return true;  // ends the wait; the stop is requested outside the lock
      if (!all) return false;
      t = trigger_in.sample;
      next = seq + 1;
      return true;
    };
    RunEachStep(
        [&](auto timeout) {
          const bool complete = notifier_.WaitFor(step_complete, timeout);
          if (missed.empty()) return complete;
          ctx_.stop->Request();  // RunEachStep then returns: the loop cannot go on
          return false;
        },
        run);
    if (missed.empty()) return 0;
    Log(LogLevel::kError, ctx_.name, "lockstep input lost: " + missed);
    return 1;
  }

  /// Wall, periodic: `cycle(newest sample of each input...)` once every `period_ns`; no cycle
  /// until each input has a sample.
  template <class Cycle, class... T>
  void RunEveryPeriod(std::uint64_t period_ns, Cycle&& cycle, CycleInput<T>&... inputs) {
    std::tuple<T...> newest;
    RunPeriodic(
        period_ns,
        [&] {
          std::lock_guard<std::mutex> lock(notifier_.mutex());
          if (!(inputs.box().LatestLocked() && ...)) return false;
          newest = std::tuple<T...>{*inputs.box().LatestLocked()...};
          return true;
        },
        [&] { std::apply(cycle, newest); });
  }

  /// One cycle per step on this thread: `take(timeout)` waits up to `timeout` for every input
  /// of the next step and copies them (true: go); then `cycle()` runs. Lockstep processes, and
  /// wall processes woken by their inputs.
  template <class Take, class Cycle>
  void RunEachStep(Take&& take, Cycle&& cycle) {
    while (!ctx_.stop->requested()) {
      const bool ready = take(kPoll);
      component_.MaybePublish();
      component_.NoteMisses();
      if (!ready) continue;
      component_.StartCounting();
      cycle();
    }
    component_.LogSummary();
  }

  /// Wall, periodic: one tick every `period_ns` (clock_nanosleep TIMER_ABSTIME; an overrun
  /// or a pause skips the ticks it covered, each counted, none replayed); `take()` copies the
  /// newest inputs (false: none yet, no cycle).
  template <class Take, class Cycle>
  void RunPeriodic(std::uint64_t period_ns, Take&& take, Cycle&& cycle) {
    PeriodicClock clock(period_ns);
    std::uint64_t ticks = 0, overrun_events = 0;
    while (!ctx_.stop->requested()) {
      const std::uint64_t skipped_before = clock.overruns();
      if (!clock.WaitNext()) {
        const std::uint64_t skipped = clock.overruns() - skipped_before;
        component_.counters().overruns += skipped;
        if (++overrun_events <= 20) {
          Log(ctx_.name, "cycle " + std::to_string(ticks) + ": period overrun (" +
                             std::to_string(skipped) + " tick(s) skipped)");
        }
      }
      ++ticks;
      component_.MaybePublish();
      component_.NoteMisses();  // those of the tick before, at about when they were counted
      if (!take()) continue;
      component_.StartCounting();
      cycle();
    }
    component_.LogSummary();
  }

  /// Wall, on arrival: each sample of `trigger` runs `cycle(sample)` on the middleware thread
  /// that delivers it (two thread wake-ups fewer on the latency path), one at a time and never
  /// while Diagnostics are published from this thread.
  template <class T, class Cycle>
  void RunOnArrival(CycleInput<T>& trigger, Cycle&& cycle) {
    std::mutex cycle_mutex;
    trigger.OnArrival([&](const T& m) {
      std::lock_guard<std::mutex> lock(cycle_mutex);
      cycle(m);
      component_.NoteMisses();
    });
    auto next_publish = std::chrono::steady_clock::now();
    while (!ctx_.stop->requested()) {
      const auto every = between_cycles_ ? between_every_ : kPoll;
      const std::uint64_t due_ns = MonotonicNs() + static_cast<std::uint64_t>(every.count());
      ctx_.stop->WaitFor(every);
      // Woken a whole interval late: this process (or the host) was paused, so any silence of
      // the inputs up to now says nothing about their writers (see paused_until_ns()).
      const std::uint64_t woke_ns = MonotonicNs();
      if (woke_ns > due_ns + static_cast<std::uint64_t>(every.count())) paused_until_ns_ = woke_ns;
      std::lock_guard<std::mutex> lock(cycle_mutex);
      if (between_cycles_) between_cycles_();
      component_.NoteMisses();  // those of a silence, with no cycle to note them
      if (std::chrono::steady_clock::now() >= next_publish) {
        component_.MaybePublish();
        next_publish = std::chrono::steady_clock::now() + kPoll;
      }
    }
    trigger.OnArrival(nullptr);
    component_.LogSummary();
  }

  /// Within a cycle, the wait for the sample of `input` that answers it. Lockstep
  /// (`deadline_ns` 0): until the newest one is `accept`ed, however long it takes (publishing
  /// Diagnostics meanwhile) unless `give_up()`. Wall: until `deadline_ns` (CLOCK_MONOTONIC),
  /// judging each arrival; a refused one is counted (samples_rejected) and waiting goes on.
  /// Empty if not answered or stopped.
  template <class T, class Accept, class GiveUp>
  std::optional<T> AwaitAnswer(CycleInput<T>& input, std::uint64_t deadline_ns, Accept&& accept,
                               GiveUp&& give_up) {
    std::optional<T> answer;
    if (deadline_ns == 0) {
      const auto answered = [&] {
        const std::optional<T>& latest = input.box().LatestLocked();
        if (ctx_.stop->requested() || !latest || !accept(*latest)) return ctx_.stop->requested();
        answer = latest;
        return true;
      };
      bool got = false;
      while (!got && !ctx_.stop->requested() && !give_up()) {
        got = notifier_.WaitFor(answered, kPoll) && !ctx_.stop->requested();
        component_.MaybePublish();
      }
      return got ? answer : std::nullopt;
    }
    const auto arrived = [&] {
      if (input.box().CountLocked() <= input.taken) return false;
      input.taken = input.box().CountLocked();
      if (accept(*input.box().LatestLocked())) {
        answer = input.box().LatestLocked();
        return true;
      }
      ++component_.counters().samples_rejected;  // refused; a valid answer may still come
      return false;
    };
    const std::uint64_t now = MonotonicNs();
    if (now >= deadline_ns ||
        !notifier_.WaitFor(arrived, std::chrono::nanoseconds(deadline_ns - now)) ||
        ctx_.stop->requested()) {
      return std::nullopt;
    }
    return answer;
  }

  /// Wall, on arrival: `check()` every `every` between cycles (never during one), e.g. to
  /// notice that the triggering input has fallen silent. Before RunOnInputs.
  void CheckBetweenCycles(std::chrono::nanoseconds every, std::function<void()> check) {
    between_every_ = every;
    between_cycles_ = std::move(check);
  }

  /// Wall, on arrival: when this process last resumed from a pause (its between-cycles thread
  /// woke a whole interval late: SIGSTOP, or a host pause that froze every process alike), 0 if
  /// never. Ages of inputs are counted from no earlier than this, so that a host pause of T ms
  /// is not taken for T ms of silence of a writer that was paused too (docs/safety.md).
  std::uint64_t paused_until_ns() const { return paused_until_ns_.load(); }

  /// Exit status after the peers did not match (0 if that was a stop request).
  int PeerFailureStatus() const { return ctx_.stop->requested() ? 0 : 1; }

 private:
  static constexpr std::chrono::milliseconds kPoll{100};  // how late a stop may be noticed
  ProcessContext& ctx_;
  Component& component_;
  Notifier& notifier_;
  std::chrono::nanoseconds between_every_{kPoll};
  std::function<void()> between_cycles_;
  std::atomic<std::uint64_t> paused_until_ns_{0};
};

}  // namespace imp::runtime
