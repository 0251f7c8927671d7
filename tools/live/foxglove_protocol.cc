#include "live/foxglove_protocol.h"

#include <nlohmann/json.hpp>

namespace imp::live {

namespace {

using nlohmann::json;

ClientOp Invalid(std::string why) {
  ClientOp op;
  op.error = std::move(why);
  return op;
}

/// The nesting depth of `text` (brackets outside strings); stops counting past the limit.
int JsonDepth(std::string_view text) {
  int depth = 0, max_depth = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      max_depth = std::max(max_depth, ++depth);
      if (max_depth > kMaxJsonDepth) return max_depth;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return max_depth;
}

/// `v` as a uint32 when it is a non-negative integer below 2^32.
bool AsUint32(const json& v, std::uint32_t* out) {
  if (!v.is_number_integer()) return false;
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > 0xFFFFFFFFull) return false;
    *out = static_cast<std::uint32_t>(u);
    return true;
  }
  const auto i = v.get<std::int64_t>();
  if (i < 0 || i > 0xFFFFFFFFll) return false;
  *out = static_cast<std::uint32_t>(i);
  return true;
}

}  // namespace

ClientOp ParseClientOp(std::string_view text) {
  if (JsonDepth(text) > kMaxJsonDepth) return Invalid("JSON nested too deeply");
  const json doc = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return Invalid("not JSON");
  if (!doc.is_object()) return Invalid("not a JSON object");
  const auto op = doc.find("op");
  if (op == doc.end() || !op->is_string()) return Invalid("no \"op\" string");
  const std::string& name = op->get_ref<const std::string&>();
  if (name == "subscribe") {
    const auto subs = doc.find("subscriptions");
    if (subs == doc.end() || !subs->is_array()) return Invalid("subscribe: no subscriptions array");
    if (subs->size() > kMaxSubscriptions) return Invalid("subscribe: too many subscriptions");
    ClientOp result;
    result.kind = ClientOp::Kind::kSubscribe;
    for (const json& s : *subs) {
      Subscription sub;
      if (!s.is_object() || !s.contains("id") || !s.contains("channelId") ||
          !AsUint32(s["id"], &sub.id) || !AsUint32(s["channelId"], &sub.channel_id)) {
        return Invalid("subscribe: each subscription needs uint32 \"id\" and \"channelId\"");
      }
      result.subscribe.push_back(sub);
    }
    return result;
  }
  if (name == "unsubscribe") {
    const auto ids = doc.find("subscriptionIds");
    if (ids == doc.end() || !ids->is_array()) {
      return Invalid("unsubscribe: no subscriptionIds array");
    }
    if (ids->size() > kMaxSubscriptions) return Invalid("unsubscribe: too many ids");
    ClientOp result;
    result.kind = ClientOp::Kind::kUnsubscribe;
    for (const json& v : *ids) {
      std::uint32_t id = 0;
      if (!AsUint32(v, &id)) return Invalid("unsubscribe: ids must be uint32");
      result.unsubscribe.push_back(id);
    }
    return result;
  }
  // The op name goes into the status text: keep it short and printable.
  std::string shown = name.substr(0, 40);
  for (char& c : shown) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F) c = '?';
  }
  return Invalid("unsupported op \"" + shown + "\" (this server only has subscribe/unsubscribe)");
}

std::string ServerInfoJson(const std::string& name,
                           const std::map<std::string, std::string>& metadata,
                           const std::string& session_id) {
  json j = {{"op", "serverInfo"},
            {"name", name},
            {"capabilities", json::array()},
            {"supportedEncodings", json::array()},
            {"metadata", metadata},
            {"sessionId", session_id}};
  return j.dump();
}

std::string AdvertiseJson(const std::vector<Channel>& channels) {
  json list = json::array();
  for (const Channel& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", "cdr"},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", "omgidl"}});
  }
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string StatusJson(StatusLevel level, const std::string& message, const std::string& id) {
  json j = {{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}};
  if (!id.empty()) j["id"] = id;
  // A message may carry a client's bytes: replace what is not UTF-8 rather than throw.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

void WriteMessageDataPrefix(std::uint32_t subscription_id, std::uint64_t receive_time_ns,
                            std::uint8_t out[kMessageDataPrefix]) {
  out[0] = 0x01;
  for (int i = 0; i < 4; ++i) out[1 + i] = static_cast<std::uint8_t>(subscription_id >> (8 * i));
  for (int i = 0; i < 8; ++i) out[5 + i] = static_cast<std::uint8_t>(receive_time_ns >> (8 * i));
}

}  // namespace imp::live
