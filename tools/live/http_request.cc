#include "live/http_request.h"

#include <openssl/sha.h>

#include <algorithm>
#include <cctype>

namespace imp::live {

namespace {

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

/// The comma-separated tokens of a header value, trimmed, empty ones dropped.
std::vector<std::string> Tokens(std::string_view value) {
  std::vector<std::string> out;
  while (!value.empty()) {
    const std::size_t comma = value.find(',');
    const std::string_view token = Trim(value.substr(0, comma));
    if (!token.empty()) out.emplace_back(token);
    if (comma == std::string_view::npos) break;
    value.remove_prefix(comma + 1);
  }
  return out;
}

HttpParse Bad(int status, std::string why) {
  HttpParse p;
  p.status = HttpParse::Status::kBad;
  p.http_status = status;
  p.error = std::move(why);
  return p;
}

bool IsTokenChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) ||
         std::string_view("!#$%&'*+-.^_`|~").find(c) != std::string_view::npos;
}

std::string Base64(const unsigned char* data, std::size_t size) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t b = (std::uint32_t{data[i]} << 16) |
                            (i + 1 < size ? std::uint32_t{data[i + 1]} << 8 : 0) |
                            (i + 2 < size ? std::uint32_t{data[i + 2]} : 0);
    out += kAlphabet[(b >> 18) & 63];
    out += kAlphabet[(b >> 12) & 63];
    out += i + 1 < size ? kAlphabet[(b >> 6) & 63] : '=';
    out += i + 2 < size ? kAlphabet[b & 63] : '=';
  }
  return out;
}

}  // namespace

HttpParse ParseHttpRequest(std::string_view bytes) {
  const std::size_t end = bytes.find("\r\n\r\n");
  if (end == std::string_view::npos) {
    if (bytes.size() >= kMaxRequestHeadBytes) return Bad(431, "request head too large");
    return {};
  }
  if (end + 4 > kMaxRequestHeadBytes) return Bad(431, "request head too large");
  std::string_view head = bytes.substr(0, end + 2);
  for (char c : head) {
    if (c == '\0' || static_cast<unsigned char>(c) >= 0x80) {
      return Bad(400, "non-ASCII byte in the request head");
    }
  }
  HttpParse parse;
  parse.head_bytes = end + 4;
  HttpRequest& r = parse.request;
  // Request line: METHOD SP TARGET SP HTTP/1.x
  const std::size_t line_end = head.find("\r\n");
  const std::string_view line = head.substr(0, line_end);
  const std::size_t sp1 = line.find(' ');
  const std::size_t sp2 = sp1 == std::string_view::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp2 == std::string_view::npos || line.find(' ', sp2 + 1) != std::string_view::npos) {
    return Bad(400, "malformed request line");
  }
  r.method = std::string(line.substr(0, sp1));
  std::string target(line.substr(sp1 + 1, sp2 - sp1 - 1));
  const std::string_view version = line.substr(sp2 + 1);
  if (version != "HTTP/1.1" && version != "HTTP/1.0") return Bad(400, "not HTTP/1.x");
  if (target.empty() || target[0] != '/') return Bad(400, "target is not an absolute path");
  target = target.substr(0, target.find_first_of("?#"));
  r.target = target;
  if (r.method != "GET") return Bad(405, "only GET is served");

  bool upgrade_websocket = false, connection_upgrade = false;
  std::string ws_version;
  std::string_view rest = head.substr(line_end + 2);
  while (!rest.empty()) {
    const std::size_t eol = rest.find("\r\n");
    const std::string_view field = rest.substr(0, eol);
    rest.remove_prefix(eol + 2);
    const std::size_t colon = field.find(':');
    if (colon == std::string_view::npos || colon == 0) return Bad(400, "malformed header line");
    const std::string_view raw_name = field.substr(0, colon);
    if (!std::all_of(raw_name.begin(), raw_name.end(), IsTokenChar)) {
      return Bad(400, "malformed header name");
    }
    const std::string name = Lower(raw_name);
    const std::string_view value = Trim(field.substr(colon + 1));
    if (name == "upgrade") {
      for (const std::string& t : Tokens(value)) upgrade_websocket |= Lower(t) == "websocket";
    } else if (name == "connection") {
      for (const std::string& t : Tokens(value)) connection_upgrade |= Lower(t) == "upgrade";
    } else if (name == "sec-websocket-key") {
      r.websocket_key = std::string(value);
    } else if (name == "sec-websocket-version") {
      ws_version = std::string(value);
    } else if (name == "sec-websocket-protocol") {
      for (std::string& t : Tokens(value)) r.subprotocols.push_back(std::move(t));
    }
  }
  if (upgrade_websocket) {
    if (!connection_upgrade) return Bad(400, "Upgrade without Connection: upgrade");
    if (ws_version != "13") return Bad(426, "Sec-WebSocket-Version must be 13");
    // 16 random bytes in base64 (§4.1): 24 characters ending in "==".
    const std::string& k = r.websocket_key;
    const bool key_ok =
        k.size() == 24 && k[22] == '=' && k[23] == '=' &&
        std::all_of(k.begin(), k.begin() + 22, [](char c) {
          return std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/';
        });
    if (!key_ok) return Bad(400, "bad Sec-WebSocket-Key");
    r.websocket = true;
  }
  parse.status = HttpParse::Status::kComplete;
  return parse;
}

std::string WebSocketAccept(const std::string& key) {
  const std::string text = key + "258EAFA5-E914-47DA-95CA-C5AB0DC85B11";
  unsigned char digest[SHA_DIGEST_LENGTH];
  SHA1(reinterpret_cast<const unsigned char*>(text.data()), text.size(), digest);
  return Base64(digest, sizeof digest);
}

std::string UpgradeResponse(const HttpRequest& request, const std::string& subprotocol) {
  std::string r =
      "HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Accept: " +
      WebSocketAccept(request.websocket_key) + "\r\n";
  if (!subprotocol.empty()) r += "Sec-WebSocket-Protocol: " + subprotocol + "\r\n";
  return r + "\r\n";
}

std::string HttpResponse(int status, const std::string& content_type, const std::string& body) {
  const char* reason = status == 200   ? "OK"
                       : status == 400 ? "Bad Request"
                       : status == 404 ? "Not Found"
                       : status == 405 ? "Method Not Allowed"
                       : status == 426 ? "Upgrade Required"
                       : status == 431 ? "Request Header Fields Too Large"
                       : status == 503 ? "Service Unavailable"
                                       : "Error";
  std::string r = "HTTP/1.1 " + std::to_string(status) + " " + reason + "\r\n";
  r += "Content-Type: " + content_type + "\r\n";
  r += "Content-Length: " + std::to_string(body.size()) + "\r\n";
  r += "Cache-Control: no-store\r\nX-Content-Type-Options: nosniff\r\n";
  if (status == 426) r += "Sec-WebSocket-Version: 13\r\n";
  r += "Connection: close\r\n\r\n";
  return r + body;
}

std::optional<std::string> StaticFileName(const std::string& target) {
  if (target == "/") return std::string("index.html");
  if (target.size() < 2 || target.size() > 64 || target[0] != '/' || target[1] == '.') {
    return std::nullopt;
  }
  const std::string name = target.substr(1);
  const bool plain = std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
  if (!plain || name.find("..") != std::string::npos) return std::nullopt;
  return name;
}

std::string ContentTypeOf(const std::string& file_name) {
  const auto ends = [&](const char* ext) {
    const std::string e(ext);
    return file_name.size() >= e.size() &&
           file_name.compare(file_name.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  return "application/octet-stream";
}

}  // namespace imp::live
