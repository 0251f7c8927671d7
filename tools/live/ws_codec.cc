#include "live/ws_codec.h"

#include <algorithm>

namespace imp::live {

std::size_t EncodeFrameHeader(WsOpcode opcode, std::uint64_t size, std::uint8_t out[10]) {
  out[0] = static_cast<std::uint8_t>(0x80u | static_cast<std::uint8_t>(opcode));
  if (size < 126) {
    out[1] = static_cast<std::uint8_t>(size);
    return 2;
  }
  if (size <= 0xFFFF) {
    out[1] = 126;
    out[2] = static_cast<std::uint8_t>(size >> 8);
    out[3] = static_cast<std::uint8_t>(size);
    return 4;
  }
  out[1] = 127;
  for (int i = 0; i < 8; ++i) out[2 + i] = static_cast<std::uint8_t>(size >> (56 - 8 * i));
  return 10;
}

std::vector<std::uint8_t> EncodeFrame(WsOpcode opcode, const std::uint8_t* payload,
                                      std::size_t size) {
  std::uint8_t header[10];
  const std::size_t n = EncodeFrameHeader(opcode, size, header);
  std::vector<std::uint8_t> frame(header, header + n);
  frame.insert(frame.end(), payload, payload + size);
  return frame;
}

std::vector<std::uint8_t> EncodeFrame(WsOpcode opcode, std::string_view payload) {
  return EncodeFrame(opcode, reinterpret_cast<const std::uint8_t*>(payload.data()), payload.size());
}

std::vector<std::uint8_t> EncodeClose(std::uint16_t code, std::string_view reason) {
  std::string payload;
  payload += static_cast<char>(code >> 8);
  payload += static_cast<char>(code & 0xFF);
  // 125 bytes of control payload at most (§5.5), cut on a UTF-8 boundary.
  std::size_t keep = std::min<std::size_t>(reason.size(), 123);
  while (keep > 0 && keep < reason.size() &&
         (static_cast<unsigned char>(reason[keep]) & 0xC0) == 0x80) {
    --keep;
  }
  payload.append(reason.substr(0, keep));
  return EncodeFrame(WsOpcode::kClose, payload);
}

bool IsValidUtf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      n = 1;
      cp = c & 0x1Fu;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2;
      cp = c & 0x0Fu;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3;
      cp = c & 0x07u;
    } else {
      return false;
    }
    if (i + n >= text.size()) return false;
    for (std::size_t k = 1; k <= n; ++k) {
      const auto cc = static_cast<unsigned char>(text[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3Fu);
    }
    static constexpr std::uint32_t kMin[4] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += n + 1;
  }
  return true;
}

void WsDecoder::Feed(const std::uint8_t* data, std::size_t size) {
  if (done_) return;
  if (offset_ > 0 && offset_ >= buffer_.size() / 2) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(offset_));
    offset_ = 0;
  }
  buffer_.insert(buffer_.end(), data, data + size);
}

WsEvent WsDecoder::Fail(std::uint16_t code, std::string why) {
  done_ = true;
  final_ = WsEvent{WsEvent::Kind::kError, code, std::move(why)};
  buffer_.clear();
  offset_ = 0;
  message_.clear();
  return final_;
}

WsEvent WsDecoder::Next() {
  for (;;) {
    if (done_) return final_;
    if (WsEvent event = NextFrame(); event.kind != WsEvent::Kind::kNeedMore || !fragment_) {
      return event;
    }
    fragment_ = false;  // a non-final data frame was taken: look at the next one
  }
}

WsEvent WsDecoder::NextFrame() {
  const std::uint8_t* p = buffer_.data() + offset_;
  const std::size_t avail = buffer_.size() - offset_;
  if (avail < 2) return {};
  const bool fin = (p[0] & 0x80) != 0;
  if ((p[0] & 0x70) != 0) return Fail(close_code::kProtocolError, "reserved bits set");
  const std::uint8_t op = p[0] & 0x0F;
  const bool masked = (p[1] & 0x80) != 0;
  if (!masked) return Fail(close_code::kProtocolError, "client frame not masked");
  const bool control = (op & 0x08) != 0;
  if (op != 0x0 && op != 0x1 && op != 0x2 && op != 0x8 && op != 0x9 && op != 0xA) {
    return Fail(close_code::kProtocolError, "unknown opcode " + std::to_string(op));
  }
  std::uint64_t length = p[1] & 0x7Fu;
  std::size_t header = 2;
  if (length == 126) {
    if (avail < 4) return {};
    length = (std::uint64_t{p[2]} << 8) | p[3];
    if (length < 126) return Fail(close_code::kProtocolError, "length not minimally encoded");
    header = 4;
  } else if (length == 127) {
    if (avail < 10) return {};
    length = 0;
    for (int i = 0; i < 8; ++i) length = (length << 8) | p[2 + i];
    if (length >> 63) return Fail(close_code::kProtocolError, "64-bit length with top bit set");
    if (length <= 0xFFFF) return Fail(close_code::kProtocolError, "length not minimally encoded");
    header = 10;
  }
  if (control && (!fin || length > 125)) {
    return Fail(close_code::kProtocolError, "fragmented or long control frame");
  }
  if (!control) {
    if (op == 0x0 && !in_message_) return Fail(close_code::kProtocolError, "stray continuation");
    if (op != 0x0 && in_message_) return Fail(close_code::kProtocolError, "interleaved message");
    const std::uint64_t total = (in_message_ ? message_.size() : 0) + length;
    if (total > max_message_) {
      return Fail(close_code::kTooBig,
                  "message of more than " + std::to_string(max_message_) + " bytes");
    }
  }
  header += 4;  // masking key
  if (avail < header || avail - header < length) return {};
  const std::uint8_t* key = p + header - 4;
  std::string payload(static_cast<std::size_t>(length), '\0');
  for (std::size_t i = 0; i < payload.size(); ++i) {
    payload[i] = static_cast<char>(p[header + i] ^ key[i & 3]);
  }
  offset_ += header + static_cast<std::size_t>(length);

  if (control) {
    if (op == 0x9) return {WsEvent::Kind::kPing, 0, std::move(payload)};
    if (op == 0xA) return {WsEvent::Kind::kPong, 0, std::move(payload)};
    // Close (§5.5.1): no body, or a 2-byte code and a UTF-8 reason.
    if (payload.size() == 1) return Fail(close_code::kProtocolError, "close frame of 1 byte");
    std::uint16_t code = 1005;
    std::string reason;
    if (payload.size() >= 2) {
      code = static_cast<std::uint16_t>((static_cast<unsigned char>(payload[0]) << 8) |
                                        static_cast<unsigned char>(payload[1]));
      reason = payload.substr(2);
      const bool valid_code = (code >= 1000 && code <= 1003) || (code >= 1007 && code <= 1011) ||
                              (code >= 3000 && code <= 4999);
      if (!valid_code) return Fail(close_code::kProtocolError, "invalid close code");
      if (!IsValidUtf8(reason)) return Fail(close_code::kInvalidPayload, "close reason not UTF-8");
    }
    done_ = true;
    final_ = WsEvent{WsEvent::Kind::kClose, code, reason};
    return final_;
  }
  if (op != 0x0) {
    in_message_ = true;
    message_opcode_ = static_cast<WsOpcode>(op);
    message_.clear();
  }
  message_ += payload;
  if (!fin) {
    fragment_ = true;
    return {};
  }
  in_message_ = false;
  WsEvent event;
  event.payload.swap(message_);
  if (message_opcode_ == WsOpcode::kText) {
    if (!IsValidUtf8(event.payload)) {
      return Fail(close_code::kInvalidPayload, "text message is not UTF-8");
    }
    event.kind = WsEvent::Kind::kText;
  } else {
    event.kind = WsEvent::Kind::kBinary;
  }
  return event;
}

}  // namespace imp::live
