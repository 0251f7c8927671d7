#pragma once
// Gaps in a recording: samples of a periodic stream that never reached the file although later
// samples of the same writer did. Used to show that a recording is complete up to a fault.

#include <cstdint>
#include <string>
#include <vector>

namespace imp::record {

/// One writer's stream on one topic, up to a cut-off time.
struct StreamGaps {
  std::string topic;
  std::string source;          ///< header.source of the writer
  std::uint64_t messages = 0;  ///< distinct sequence numbers logged before the cut-off
  std::uint64_t first_seq = 0, last_seq = 0;
  std::uint64_t missing = 0;  ///< sequence numbers in [first_seq, last_seq] not in the file
};

/// For every periodic and state topic (DESIGN §3: the streams a run is judged by) and every
/// writer on it, the samples missing among those the recorder logged before `before_log_ns`
/// (MCAP log time: CLOCK_REALTIME at reception, ns). Repeated sequence numbers (joint_io
/// re-sends a torque) count once. Samples lost after a writer's last logged one before the
/// cut-off are not seen (nothing tells that they were published before it). Throws imp::Error
/// naming the file if it cannot be read or a payload does not decode.
std::vector<StreamGaps> RecordingGapsBefore(const std::string& path, std::uint64_t before_log_ns);

}  // namespace imp::record
