#pragma once
// The QoS of one writer or reader, as a value (each transport backend maps it to its vendor's
// policies).

#include <chrono>
#include <optional>

namespace imp::contract {

/// How a writer's liveliness is asserted. Manual by topic: by each write (what a periodic stream
/// does anyway). Fast DDS 2.9 treats automatic liveliness of all remote writers as one: any
/// alive automatic writer keeps a killed process's writers alive (Fast-DDS issue #4373, fixed
/// after 2.9), so the periodic streams use manual by topic.
enum class LivelinessKind { kAutomatic, kManualByTopic };

/// QoS of one writer or reader; both ends of a topic must be compatible (offered deadline <=
/// requested, reliable writer for a reliable reader, lease of the writer <= lease of the reader).
struct TopicQos {
  bool reliable = false;
  int history_depth = 1;  ///< keep-last depth; 0 means keep-all
  bool transient_local = false;
  std::optional<std::chrono::nanoseconds> deadline;
  std::optional<std::chrono::nanoseconds> liveliness_lease;  ///< none: infinite
  LivelinessKind liveliness_kind = LivelinessKind::kAutomatic;
};

}  // namespace imp::contract
