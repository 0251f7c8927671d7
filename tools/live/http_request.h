#pragma once
// The HTTP/1.1 request head a browser or a Foxglove client sends first (RFC 9112 §3), parsed
// without sockets: a plain GET of the page's files or the WebSocket upgrade of RFC 6455 §4.2.1,
// and the server's answers to both.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace imp::live {

/// Largest request head accepted (request line and headers, with the blank line).
constexpr std::size_t kMaxRequestHeadBytes = 8192;

/// A parsed request head.
struct HttpRequest {
  std::string method;         ///< "GET"
  std::string target;         ///< "/index.html" (the query, if any, removed)
  bool websocket = false;     ///< Upgrade: websocket with Connection: upgrade and version 13
  std::string websocket_key;  ///< Sec-WebSocket-Key (24 base64 characters)
  std::vector<std::string> subprotocols;  ///< Sec-WebSocket-Protocol, in the client's order
};

/// The outcome of looking at the bytes received so far.
struct HttpParse {
  enum class Status { kIncomplete, kComplete, kBad };
  Status status = Status::kIncomplete;
  HttpRequest request;
  std::size_t head_bytes = 0;  ///< length of the head, blank line included (kComplete)
  int http_status = 0;         ///< kBad: 400, 405, 426 or 431
  std::string error;           ///< kBad: why, for the log and the response body
};

/// Parses the request head at the start of `bytes`; kIncomplete until the blank line arrives
/// (kBad with 431 beyond kMaxRequestHeadBytes).
HttpParse ParseHttpRequest(std::string_view bytes);

/// base64(SHA-1(key + the RFC's GUID)): the Sec-WebSocket-Accept value of §4.2.2.
std::string WebSocketAccept(const std::string& key);

/// The 101 response that accepts an upgrade, choosing `subprotocol` (none when empty).
std::string UpgradeResponse(const HttpRequest& request, const std::string& subprotocol);

/// A complete response with `status`, a Content-Type and a body; the connection closes after it.
std::string HttpResponse(int status, const std::string& content_type, const std::string& body);

/// The name of a file of the page folder that `target` asks for ("/" -> "index.html"), or
/// nothing when the target is not one plain file name (no '/', "..", hidden or odd characters).
std::optional<std::string> StaticFileName(const std::string& target);

/// The Content-Type of a file of the page by its extension.
std::string ContentTypeOf(const std::string& file_name);

}  // namespace imp::live
