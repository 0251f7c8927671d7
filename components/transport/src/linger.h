#pragma once

// How long a participant's writers may still wait, as they are deleted, for their readers to
// acknowledge what they wrote. A reliable sample lost on the way (a full socket buffer at a
// recorder that reads every topic) is repaired only after the writer's next heartbeat (50 ms in
// Fast DDS here): a process that stops at once after its last write would take the repair with
// it, and the recorder would lack the run's last step (seen in a secure lockstep run). A dead
// reader never acknowledges, so the wait is bounded, and by one budget for every writer of the
// participant, started at the first deletion: a stop is at most `total` later. Fast DDS 2.9
// deletes a writer at once, so its backend waits; Cyclone's dds_delete lingers by itself (its
// WriterLingerDuration, 1 s per writer).

#include <algorithm>
#include <chrono>
#include <mutex>
#include <optional>

namespace imp::transport::detail {

class LingerBudget {
 public:
  explicit LingerBudget(std::chrono::nanoseconds total) : total_(total) {}

  /// What is left of the budget (its clock starts at the first call); never negative.
  std::chrono::nanoseconds Remaining() {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (!deadline_) deadline_ = now + total_;
    return std::max(std::chrono::nanoseconds(0),
                    std::chrono::duration_cast<std::chrono::nanoseconds>(*deadline_ - now));
  }

 private:
  std::chrono::nanoseconds total_;
  std::mutex mutex_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
};

/// The budget of every Fast DDS participant, as Cyclone's default linger: 300 ms (six
/// heartbeats) was too short once, on a loaded machine where the recorder ran behind (the run's
/// last two JointStates missing); the arm is not affected, the amplifiers' watchdog brakes it
/// once joint_io stops commanding.
inline constexpr std::chrono::milliseconds kWriterLinger{1000};

}  // namespace imp::transport::detail
