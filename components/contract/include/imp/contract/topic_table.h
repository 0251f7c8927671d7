#pragma once
// Every topic of the system (generated from idl/contract.yaml into topics.h) as a list, and the
// QoS of a topic's class, for tools that handle all topics generically (recorder, replay, bridge).

#include <vector>

#include "imp/contract/qos_profile.h"
#include "imp/contract/topic_qos.h"
#include "imp/contract/topics.h"

namespace imp::contract {

/// All topics of kTopics, in the order of contract.yaml.
const std::vector<TopicInfo>& AllTopics();

/// The class's QoS in `profile` (what writers and readers of such a topic use).
const TopicQos& QosOf(const QosProfile& profile, QosClass qos_class);

}  // namespace imp::contract
