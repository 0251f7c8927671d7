#pragma once

// Communication status counters of writers and readers, and a small thread-safe board that DDS
// listener callbacks update and that callers can wait on (no sleeps as synchronisation).

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

namespace imp::transport {

/// Cumulative status of one writer, as reported by the DDS listener callbacks.
struct WriterStatus {
  std::uint64_t offered_deadline_missed = 0;  ///< periods in which the writer wrote nothing
  std::uint64_t liveliness_lost = 0;          ///< times the writer failed to assert liveliness
  std::uint64_t incompatible_qos = 0;         ///< readers found but not matched (QoS mismatch)
  int matched_readers = 0;                    ///< readers currently matched
};

/// An RTPS endpoint's GUID (12-byte participant prefix, 4-byte entity id) as the middleware
/// reports it: what names a writer in logs and Diagnostics, the same on both vendors.
struct Guid {
  std::array<std::uint8_t, 16> bytes{};
  bool operator==(const Guid& o) const { return bytes == o.bytes; }
  bool operator!=(const Guid& o) const { return bytes != o.bytes; }
};
/// "0110a3f4.…": the prefix's 12 bytes in three groups of four and the entity id, in hex.
std::string ToString(const Guid& guid);

/// Who wrote a sample that a reader delivers.
struct SampleOrigin {
  Guid writer;
};

/// A writer matched by a reader: its GUID, and the reader's local handle for it (vendor's own).
struct MatchedWriter {
  Guid guid;
  std::uint64_t handle = 0;
};

/// Cumulative status of one reader, as reported by the DDS listener callbacks.
struct ReaderStatus {
  static constexpr int kListedWriters = 8;      ///< Matched writers whose GUIDs are kept.
  std::uint64_t requested_deadline_missed = 0;  ///< periods in which no sample arrived
  std::uint64_t liveliness_changed = 0;         ///< liveliness-changed events received
  std::uint64_t liveliness_lost = 0;            ///< matched writers that went alive -> not alive
  int alive_writers = 0;                        ///< matched writers currently alive
  std::uint64_t samples_lost = 0;               ///< samples the middleware knows it lost
  std::uint64_t samples_rejected = 0;           ///< samples rejected for lack of resources
  std::uint64_t incompatible_qos = 0;           ///< writers found but not matched (QoS mismatch)
  int matched_writers = 0;                      ///< writers currently matched
  /// The first kListedWriters matched writers (listed_writers of them), in order of matching.
  std::array<MatchedWriter, kListedWriters> writers{};
  int listed_writers = 0;
  /// Adds a matched writer to the list (when there is room); removes it on unmatch.
  void ListWriter(const MatchedWriter& w);
  void UnlistWriter(std::uint64_t handle);
};

/// Holds a status struct behind a mutex; updates wake every waiter. Safe to use from any thread.
template <class Status>
class StatusBoard {
 public:
  /// Applies `change` to the status under the lock, then notifies waiters.
  template <class Change>
  void Update(Change&& change) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      change(status_);
    }
    changed_.notify_all();
  }

  /// Returns a consistent copy of the status.
  Status Snapshot() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
  }

  /// Blocks until `done(status)` holds or `timeout` passes; returns whether it holds.
  bool WaitFor(const std::function<bool(const Status&)>& done,
               std::chrono::nanoseconds timeout) const {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return done(status_); });
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  Status status_{};
};

}  // namespace imp::transport
