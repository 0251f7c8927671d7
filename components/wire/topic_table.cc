#include "wire/topic_table.h"

#include "wire/topics.h"

namespace imp::wire {

const std::vector<TopicInfo>& AllTopics() {
  using transport::MessageType;
  static const std::vector<TopicInfo> kTopics = {
      {kJointState, MessageType::kJointState, QosClass::kPeriodic, 1},
      {kJointCommand, MessageType::kJointCommand, QosClass::kPeriodic, 1},
      {kWrench, MessageType::kWrench, QosClass::kPeriodic, 1},
      {kCartesianSetpoint, MessageType::kCartesianSetpoint, QosClass::kPeriodic, 1},
      {kControllerState, MessageType::kControllerState, QosClass::kState, 1},
      {kModeCommand, MessageType::kModeCommand, QosClass::kCommand, 1},      // imp_run
      {kDiagnostics, MessageType::kDiagnostics, QosClass::kDiagnostics, 5},  // every process
      {kPlantJoints, MessageType::kPlantJoints, QosClass::kPeriodic, 1},
      {kPlantWrench, MessageType::kPlantWrench, QosClass::kPeriodic, 1},
      {kActuatorCommand, MessageType::kActuatorCommand, QosClass::kPeriodic, 1},
      {kPlantTruth, MessageType::kPlantTruth, QosClass::kState, 1},
  };
  return kTopics;
}

const char* QosClassName(QosClass qos_class) {
  switch (qos_class) {
    case QosClass::kPeriodic:
      return "periodic";
    case QosClass::kState:
      return "state";
    case QosClass::kDiagnostics:
      return "diagnostics";
    case QosClass::kCommand:
      return "command";
  }
  return "periodic";
}

}  // namespace imp::wire
