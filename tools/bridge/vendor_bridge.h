#pragma once
// The bridge behind imp_bridge: joins two DDS participants (side A and side B, typically of
// different vendors) by forwarding every sample of every topic from one to the other. It lets
// Cyclone processes take part in a Fast DDS discovery-server deployment: the server only admits
// Fast DDS clients, so the Cyclone processes discover the bridge's Cyclone participant by unicast
// peers and reach the clients through it (docs/deploy.md).
//
// No sample is forwarded back where it came from: every message carries header.source, and a
// sample goes A -> B only if its source does not live on side B, B -> A only if it does.

#include <atomic>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "imp/contract/qos_profile.h"
#include "imp/contract/topic_table.h"
#include "imp/transport/transport.h"

namespace imp::bridge {

/// What to forward.
struct BridgeOptions {
  std::vector<contract::TopicInfo> topics = contract::AllTopics();
  /// header.source of every writer on side B (e.g. "plant", "force_sensor"); every other source
  /// is taken to be on side A.
  std::set<std::string> b_sources;
  /// Forward a topic only the ways its publishers (contract.yaml's access:) can send it: no
  /// writer on a side where nothing would be forwarded to (to joint_io a silent second
  /// JointCommand writer is a rogue answerer), and nothing forwarded that the contract does not
  /// let that side's sources publish. Off: every topic both ways (a generic bridge).
  bool contract_directions = false;
};

/// Which ways `topic` is forwarded under `options`: {A to B, B to A}.
std::pair<bool, bool> Directions(const contract::TopicInfo& topic, const BridgeOptions& options);

/// Forwarded samples of one topic.
struct BridgeTopicStats {
  std::string topic;
  std::uint64_t a_to_b = 0;
  std::uint64_t b_to_a = 0;
  std::uint64_t write_errors = 0;  ///< forwards that the destination writer refused
};

/// Forwards the selected topics between `a` and `b` from construction to destruction. Each
/// side's writer offers the topic's QoS class of `qos` (deadline and liveliness included, so a
/// reader behind the bridge still sees its writer fall silent); each side's reader is the
/// recorder's (same reliability and durability, deep history, no deadline: matches any writer).
/// A reader's callback only queues the sample; one thread per topic and direction writes the
/// queue in order, so no middleware callback ever waits on the other vendor's locks.
class VendorBridge {
 public:
  /// Creates every writer, then every reader; throws transport::TransportError.
  VendorBridge(transport::Participant& a, transport::Participant& b,
               const contract::QosProfile& qos, BridgeOptions options);
  ~VendorBridge();
  VendorBridge(const VendorBridge&) = delete;
  VendorBridge& operator=(const VendorBridge&) = delete;

  std::vector<BridgeTopicStats> Stats() const;

 private:
  struct Link;
  template <class T>
  struct TypedLink;
  std::vector<std::unique_ptr<Link>> links_;
};

}  // namespace imp::bridge
