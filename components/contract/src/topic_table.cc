#include "imp/contract/topic_table.h"

namespace imp::contract {

const std::vector<TopicInfo>& AllTopics() {
  static const std::vector<TopicInfo> kAll(kTopics.begin(), kTopics.end());
  return kAll;
}

const TopicQos& QosOf(const QosProfile& profile, QosClass qos_class) {
  switch (qos_class) {
    case QosClass::kPeriodic:
      return profile.periodic;
    case QosClass::kPeriodicAhead:
      return profile.periodic_ahead;
    case QosClass::kState:
      return profile.state;
    case QosClass::kDiagnostics:
      return profile.diagnostics;
    case QosClass::kCommand:
      return profile.command;
  }
  return profile.periodic;
}

}  // namespace imp::contract
