#pragma once
// Every topic of the system with its message type, QoS class (qos.yaml) and the number of
// writers the paper's system has on it (docs/messages.md), for tools that handle all topics
// generically (recorder, replay).

#include <string>
#include <vector>

#include "imp/transport/messages.h"

namespace imp::wire {

/// The stream classes of qos.yaml.
enum class QosClass { kPeriodic, kState, kDiagnostics, kCommand };

/// One topic of components/wire/topics.h.
struct TopicInfo {
  const char* name;
  transport::MessageType type;
  QosClass qos_class;
  int system_writers;  ///< writers in the paper's system (imp_run and its five processes)
};

/// All topics of topics.h, in declaration order.
const std::vector<TopicInfo>& AllTopics();

/// "periodic", "state", "diagnostics" or "command".
const char* QosClassName(QosClass qos_class);

}  // namespace imp::wire
