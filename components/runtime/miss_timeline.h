#pragma once
// When a process's deadline misses happened, so that imp_run can set each against the host's
// measured pauses (docs/qos.md, "Which misses the host explains").

#include <cstdint>
#include <string>
#include <vector>

namespace imp::runtime {

/// `count` deadline misses noticed at `t_ns` [ns, CLOCK_MONOTONIC] (the clock every process on
/// a host shares).
struct MissEvent {
  std::uint64_t t_ns = 0;
  std::uint64_t count = 0;
};

/// A process's misses in the order it noticed them: its cumulative count is noted each cycle,
/// and every increase becomes one event. Storage is reserved up front (no allocation in the
/// loop); misses past `capacity` events keep their count but lose their time (`untimed`).
class MissTimeline {
 public:
  explicit MissTimeline(std::size_t capacity = std::size_t{1} << 16);
  /// Notes the cumulative miss count `total` at `t_ns`; an increase over the last is an event.
  void Note(std::uint64_t t_ns, std::uint64_t total);
  const std::vector<MissEvent>& events() const { return events_; }
  std::uint64_t untimed() const { return untimed_; }

 private:
  std::size_t capacity_;
  std::vector<MissEvent> events_;
  std::uint64_t last_total_ = 0, untimed_ = 0;
};

/// Writes `timeline` to `path` as text ("# imp miss timeline 1", then "T_NS COUNT" lines, then
/// "untimed N"). Throws imp::Error naming the path if it cannot be written.
void WriteMissTimeline(const MissTimeline& timeline, const std::string& path);

/// A miss timeline as read back from its file.
struct MissFile {
  std::vector<MissEvent> events;
  std::uint64_t untimed = 0;
};

/// Reads a file written by WriteMissTimeline. Throws imp::Error naming the path and line of
/// anything else (a missing file, a truncated one, a bad number).
MissFile ReadMissTimeline(const std::string& path);

}  // namespace imp::runtime
