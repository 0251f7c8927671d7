#pragma once
// Completeness of a recording up to a fault: samples that were published (or seen by another
// reader) but never reached the file.

#include <cstdint>
#include <map>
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

/// The streams whose header.seq is the writer's own count of samples, one per cycle (JointState,
/// Wrench and the plant's three outputs): every number was published, so a hole is a sample the
/// recorder lost. (JointCommand, ControllerState, CartesianSetpoint and ActuatorCommand echo the
/// JointState they answer: a writer that skips one, say after a stall, leaves a hole by itself.)
const std::vector<std::string>& CountedStreams();

/// For every counted stream and every writer on it, the samples missing among those the recorder
/// received before `before_log_ns` (CLOCK_REALTIME at reception, ns: the publish time, or the
/// log time of a schema-1 recording). Repeated
/// sequence numbers count once. Samples lost after a writer's last logged one before the cut-off
/// are not seen (nothing tells that they were published before it). Throws imp::Error naming the
/// file if it cannot be read or a payload does not decode.
std::vector<StreamGaps> RecordingGapsBefore(const std::string& path, std::uint64_t before_log_ns);

/// Messages per topic in the file, every channel's (read through its index; nothing decoded).
/// Throws like RecordingGapsBefore.
std::map<std::string, std::uint64_t> MessagesPerTopic(const std::string& path);

/// How many of `seqs` (header.seq of samples another reader received from `source` on `topic`)
/// are not in the recording at all. Throws like RecordingGapsBefore.
std::uint64_t MissingFromRecording(const std::string& path, const std::string& topic,
                                   const std::string& source,
                                   const std::vector<std::uint64_t>& seqs);

}  // namespace imp::record
