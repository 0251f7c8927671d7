#pragma once
// Mailboxes filled by DDS reader callbacks and drained by a process's cycle thread: the newest
// sample of a stream, or in lockstep the sample of a given step among the few newest (a writer
// may publish one step ahead); several mailboxes share one Notifier so the cycle can wait for a
// condition over all of them.

#include <algorithm>
#include <array>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>

#include "runtime/periodic_clock.h"

namespace imp::runtime {

/// A mutex and condition variable shared by the mailboxes of one process.
class Notifier {
 public:
  /// Runs `change` under the lock and wakes the waiters.
  template <class F>
  void Update(F&& change) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      change();
    }
    changed_.notify_all();
  }
  /// Waits until `ready()` (evaluated under the lock) holds, or `timeout`; returns ready().
  template <class Pred>
  bool WaitFor(Pred&& ready, std::chrono::nanoseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, ready);
  }
  /// Wakes waiters so that they re-check their conditions (e.g. on a stop request).
  void Poke() { changed_.notify_all(); }

  std::mutex& mutex() { return mutex_; }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
};

/// A sample with the CLOCK_MONOTONIC time it arrived here.
template <class T>
struct Arrived {
  T sample;
  std::uint64_t arrival_ns = 0;
  /// Time since arrival at `now_ns` in periods of `period_ns`, counted from no earlier than
  /// `not_before_ns` (CycleDriver::paused_until_ns(): a pause of this process is no age).
  double AgePeriods(std::uint64_t now_ns, std::uint64_t period_ns,
                    std::uint64_t not_before_ns = 0) const {
    const std::uint64_t from = std::max(arrival_ns, std::min(not_before_ns, now_ns));
    return static_cast<double>(now_ns - from) / static_cast<double>(period_ns);
  }
};

/// What a Mailbox holds of one step (Mailbox::FindStepLocked).
enum class StepLookup {
  kFound,   ///< the sample of that step is held
  kNotYet,  ///< no sample of that step or a later one has arrived yet
  kMissed,  ///< a later step's sample is held but not this one: it will never be (see below)
};

/// Holds the newest `Depth` samples of one stream (a fixed ring, copied into: no allocation per
/// sample) and how many have arrived. Depth 1: the newest only. A deeper ring lets a lockstep
/// cycle find the sample of its step although the writer has already sent the next one.
template <class T, std::size_t Depth = 1>
class Mailbox {
  static_assert(Depth >= 1, "a mailbox holds at least the newest sample");

 public:
  static constexpr std::size_t kDepth = Depth;

  explicit Mailbox(Notifier* notifier) : notifier_(notifier) {}

  /// Called from the middleware thread.
  void Put(const T& value) {
    const std::uint64_t now = MonotonicNs();
    notifier_->Update([&] {
      ring_[count_ % Depth] = value;
      arrival_ns_[count_ % Depth] = now;
      ++count_;
    });
  }
  /// Copies under the lock.
  std::optional<T> Latest() const {
    std::lock_guard<std::mutex> lock(notifier_->mutex());
    return LatestLocked();
  }
  std::uint64_t arrival_ns() const {
    std::lock_guard<std::mutex> lock(notifier_->mutex());
    return ArrivalLocked();
  }
  std::uint64_t count() const {
    std::lock_guard<std::mutex> lock(notifier_->mutex());
    return count_;
  }
  /// For use inside Notifier::WaitFor predicates (the lock is already held).
  const std::optional<T>& LatestLocked() const { return ring_[Newest()]; }
  std::uint64_t CountLocked() const { return count_; }
  /// CLOCK_MONOTONIC time the newest sample arrived (local clock: valid across hosts); 0: none.
  std::uint64_t ArrivalLocked() const { return arrival_ns_[Newest()]; }
  /// The held sample whose header.seq is `seq`, copied with its arrival time into `*out` if
  /// found (lock held). One writer's samples arrive in seq order (reliable), so once a later
  /// step's sample is the newest, a step not held will never come: it was overwritten by
  /// Depth later ones (the writer ran more than Depth - 1 steps ahead) or never sent — kMissed.
  StepLookup FindStepLocked(std::uint64_t seq, Arrived<T>* out) const {
    for (std::size_t i = 0; i < std::min<std::uint64_t>(count_, Depth); ++i) {
      const std::size_t at = (count_ - 1 - i) % Depth;  // newest first
      if (ring_[at]->header.seq == seq) {
        out->sample = *ring_[at];  // assigned: a string's capacity is reused, nothing allocated
        out->arrival_ns = arrival_ns_[at];
        return StepLookup::kFound;
      }
    }
    return count_ > 0 && LatestLocked()->header.seq > seq ? StepLookup::kMissed
                                                          : StepLookup::kNotYet;
  }

 private:
  std::size_t Newest() const { return (count_ + Depth - 1) % Depth; }  // empty slot if none

  Notifier* notifier_;
  std::array<std::optional<T>, Depth> ring_{};
  std::array<std::uint64_t, Depth> arrival_ns_{};
  std::uint64_t count_ = 0;
};

}  // namespace imp::runtime
