#pragma once
// Newest-sample mailboxes filled by DDS reader callbacks and drained by a process's cycle thread;
// several mailboxes share one Notifier so the cycle can wait for a condition over all of them.

#include <chrono>
#include <condition_variable>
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

/// Holds the newest sample of one stream and how many have arrived.
template <class T>
class Mailbox {
 public:
  explicit Mailbox(Notifier* notifier) : notifier_(notifier) {}

  /// Called from the middleware thread.
  void Put(const T& value) {
    const std::uint64_t now = MonotonicNs();
    notifier_->Update([&] {
      latest_ = value;
      arrival_ns_ = now;
      ++count_;
    });
  }
  /// Copies under the lock.
  std::optional<T> Latest() const {
    std::lock_guard<std::mutex> lock(notifier_->mutex());
    return latest_;
  }
  std::uint64_t arrival_ns() const {
    std::lock_guard<std::mutex> lock(notifier_->mutex());
    return arrival_ns_;
  }
  std::uint64_t count() const {
    std::lock_guard<std::mutex> lock(notifier_->mutex());
    return count_;
  }
  /// For use inside Notifier::WaitFor predicates (the lock is already held).
  const std::optional<T>& LatestLocked() const { return latest_; }
  std::uint64_t CountLocked() const { return count_; }
  /// CLOCK_MONOTONIC time the newest sample arrived (local clock: valid across hosts).
  std::uint64_t ArrivalLocked() const { return arrival_ns_; }

 private:
  Notifier* notifier_;
  std::optional<T> latest_;
  std::uint64_t count_ = 0;
  std::uint64_t arrival_ns_ = 0;
};

}  // namespace imp::runtime
