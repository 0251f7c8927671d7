#pragma once
// The JSON and binary messages of the foxglove.websocket.v1 subprotocol that imp_live uses
// (https://github.com/foxglove/ws-protocol, docs/spec.md), without sockets: the server's
// serverInfo, advertise, status and messageData, and a strict parser of the client's
// subscribe / unsubscribe ops. Every other op, and anything malformed, is a ClientOp of kind
// kInvalid with the reason, to be answered with an error status.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace imp::live {

constexpr const char* kSubprotocol = "foxglove.websocket.v1";

/// One advertised channel: a DDS topic with its CDR encoding and OMG IDL schema.
struct Channel {
  std::uint32_t id = 0;
  std::string topic;        ///< "imp/joint_state"
  std::string schema_name;  ///< "imp_msgs::JointState"
  std::string schema;       ///< the IDL text defining schema_name
};

/// A subscription the client asks for: its own id for the messages, and a channel.
struct Subscription {
  std::uint32_t id = 0;
  std::uint32_t channel_id = 0;
};

/// A decoded client text message.
struct ClientOp {
  enum class Kind { kSubscribe, kUnsubscribe, kInvalid };
  Kind kind = Kind::kInvalid;
  std::vector<Subscription> subscribe;     ///< kSubscribe
  std::vector<std::uint32_t> unsubscribe;  ///< kUnsubscribe: subscription ids
  std::string error;                       ///< kInvalid: why
};

/// Largest number of subscriptions one op may carry (and one client may hold).
constexpr std::size_t kMaxSubscriptions = 1024;
/// Deepest JSON nesting accepted before parsing (a client op needs 3).
constexpr int kMaxJsonDepth = 16;

/// Parses one client text message.
ClientOp ParseClientOp(std::string_view text);

/// Status levels of the spec.
enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

std::string ServerInfoJson(const std::string& name,
                           const std::map<std::string, std::string>& metadata,
                           const std::string& session_id);
std::string AdvertiseJson(const std::vector<Channel>& channels);
std::string StatusJson(StatusLevel level, const std::string& message, const std::string& id = "");

/// Size of the messageData prefix: opcode 0x01, uint32 subscription id, uint64 timestamp.
constexpr std::size_t kMessageDataPrefix = 1 + 4 + 8;
/// Writes that prefix (little-endian) to `out`.
void WriteMessageDataPrefix(std::uint32_t subscription_id, std::uint64_t receive_time_ns,
                            std::uint8_t out[kMessageDataPrefix]);

}  // namespace imp::live
