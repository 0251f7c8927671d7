#pragma once
// The WebSocket wire format of RFC 6455 as imp_live speaks it, without sockets: the server's
// frames (unmasked, never fragmented) and a decoder of a client's byte stream that enforces the
// RFC (masked frames, no reserved bits, short unfragmented control frames, valid UTF-8 text) and
// a maximum message size. A violation is an event with the close code to send, never an
// exception or a read past the input.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace imp::live {

/// RFC 6455 §5.2 opcodes.
enum class WsOpcode : std::uint8_t {
  kContinuation = 0x0,
  kText = 0x1,
  kBinary = 0x2,
  kClose = 0x8,
  kPing = 0x9,
  kPong = 0xA,
};

/// RFC 6455 §7.4.1 close codes used here.
namespace close_code {
constexpr std::uint16_t kNormal = 1000;
constexpr std::uint16_t kGoingAway = 1001;
constexpr std::uint16_t kProtocolError = 1002;
constexpr std::uint16_t kUnsupportedData = 1003;
constexpr std::uint16_t kInvalidPayload = 1007;
constexpr std::uint16_t kPolicyViolation = 1008;
constexpr std::uint16_t kTooBig = 1009;
}  // namespace close_code

/// One server frame: FIN set, no mask (a server never masks, §5.1).
std::vector<std::uint8_t> EncodeFrame(WsOpcode opcode, const std::uint8_t* payload,
                                      std::size_t size);
std::vector<std::uint8_t> EncodeFrame(WsOpcode opcode, std::string_view payload);
/// A close frame with `code` and a reason (cut to fit the 125-byte control payload).
std::vector<std::uint8_t> EncodeClose(std::uint16_t code, std::string_view reason);
/// The header of an unmasked, unfragmented server frame of `size` payload bytes (2, 4 or 10
/// bytes), for building a frame in place.
std::size_t EncodeFrameHeader(WsOpcode opcode, std::uint64_t size, std::uint8_t out[10]);

/// True when `text` is well-formed UTF-8 (no overlong forms, surrogates or code points past
/// U+10FFFF), as §8.1 requires of a text message.
bool IsValidUtf8(std::string_view text);

/// What the decoder found next in a client's stream.
struct WsEvent {
  enum class Kind {
    kNeedMore,  ///< no complete frame yet
    kText,      ///< a whole text message (defragmented, UTF-8 checked)
    kBinary,    ///< a whole binary message (defragmented)
    kPing,      ///< answer with a pong carrying `payload`
    kPong,
    kClose,  ///< the client's close: `code` (1005 when it gave none) and its reason in `payload`
    kError,  ///< the stream broke the RFC or a limit: close with `code`, `payload` says why
  };
  Kind kind = Kind::kNeedMore;
  std::uint16_t code = 0;
  std::string payload;
};

/// Decodes a client's frames (RFC 6455 §5) from the bytes read off its socket. After an error
/// or a close the decoder stays in that state: the connection is to be closed.
class WsDecoder {
 public:
  /// `max_message_bytes`: the largest (defragmented) message accepted; beyond it the decoder
  /// reports close code 1009 as soon as a frame header announces more.
  explicit WsDecoder(std::size_t max_message_bytes) : max_message_(max_message_bytes) {}

  /// Appends bytes read from the socket.
  void Feed(const std::uint8_t* data, std::size_t size);
  /// The next event; kNeedMore until a whole frame is buffered.
  WsEvent Next();
  /// Bytes buffered and not yet decoded (bounded by one frame's header and payload).
  std::size_t buffered() const { return buffer_.size() - offset_; }

 private:
  WsEvent NextFrame();  // one frame; sets fragment_ after a non-final data frame
  WsEvent Fail(std::uint16_t code, std::string why);

  std::size_t max_message_;
  std::vector<std::uint8_t> buffer_;
  std::size_t offset_ = 0;  // start of the undecoded bytes in buffer_
  bool in_message_ = false;
  WsOpcode message_opcode_ = WsOpcode::kText;
  std::string message_;
  bool fragment_ = false;
  bool done_ = false;
  WsEvent final_;
};

}  // namespace imp::live
