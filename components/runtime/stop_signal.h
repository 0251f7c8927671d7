#pragma once
// SIGINT/SIGTERM as a stop request that threads can poll or wait on.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace imp::runtime {

/// Blocks SIGINT and SIGTERM in every thread (construct it first in main, before DDS starts its
/// threads) and turns their arrival into a stop request, on a dedicated sigwait thread.
class StopSignal {
 public:
  StopSignal();
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  bool requested() const { return requested_.load(); }
  /// Signal number that asked to stop (0 if none, or if Request() was called).
  int signal_number() const { return signal_.load(); }
  /// Waits up to `timeout`; true if a stop was requested.
  bool WaitFor(std::chrono::nanoseconds timeout);
  /// Requests a stop from inside the program (e.g. the task finished).
  void Request();

 private:
  std::atomic<bool> requested_{false};
  std::atomic<int> signal_{0};
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread waiter_;
};

}  // namespace imp::runtime
