// libFuzzer harness: imp_live's client-message parser (tools/live, imp_live_protocol) on
// arbitrary bytes, as a client's TCP stream: an HTTP request head, then WebSocket frames fed in
// chunks, every text message through the foxglove.websocket.v1 op parser (and the whole input
// through that parser too).
//
// Invariants: the head parser says incomplete, complete (with a head length inside the input)
// or bad (with a 4xx status); the decoder never buffers more than one frame of the limit plus
// the chunk it was fed, a text message is valid UTF-8 within the limit, an error carries a close
// code of RFC 6455 and after it the decoder only repeats it; an op is valid or has a short
// reason. No exception, no crash, no read outside the buffer (ASan).

#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.h"
#include "live/foxglove_protocol.h"
#include "live/http_request.h"
#include "live/ws_codec.h"

namespace {

using namespace imp::live;

constexpr std::size_t kMaxMessage = 4096;

void CheckOp(std::string_view text) {
  const ClientOp op = ParseClientOp(text);
  if (op.kind == ClientOp::Kind::kInvalid) {
    imp::fuzz::Check(!op.error.empty() && op.error.size() < 200, "op error without short reason");
  } else {
    imp::fuzz::Check(
        op.subscribe.size() <= kMaxSubscriptions && op.unsubscribe.size() <= kMaxSubscriptions,
        "op beyond the subscription limit");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  CheckOp(input);
  const HttpParse head = ParseHttpRequest(input);
  std::size_t start = 0;
  if (head.status == HttpParse::Status::kBad) {
    imp::fuzz::Check(head.http_status >= 400 && head.http_status < 500, "bad without 4xx");
    return 0;
  }
  if (head.status == HttpParse::Status::kComplete) {
    imp::fuzz::Check(head.head_bytes <= size, "head longer than the input");
    if (head.request.websocket) {
      imp::fuzz::Check(WebSocketAccept(head.request.websocket_key).size() == 28, "accept length");
    }
    start = head.head_bytes;
  }
  // The chunk size comes from the first byte, so that frame boundaries fall anywhere.
  const std::size_t chunk = size > 0 ? 1 + data[0] % 64 : 1;
  WsDecoder decoder(kMaxMessage);
  bool failed = false;
  std::uint16_t failed_code = 0;
  for (std::size_t at = start; at < size;) {
    const std::size_t n = std::min(chunk, size - at);
    decoder.Feed(data + at, n);
    at += n;
    for (int i = 0; i < 10000; ++i) {
      const WsEvent e = decoder.Next();
      if (e.kind == WsEvent::Kind::kNeedMore) break;
      if (failed) {
        imp::fuzz::Check(e.kind == WsEvent::Kind::kError && e.code == failed_code,
                         "decoder went on after an error");
        break;
      }
      if (e.kind == WsEvent::Kind::kError) {
        imp::fuzz::Check(e.code == close_code::kProtocolError ||
                             e.code == close_code::kInvalidPayload || e.code == close_code::kTooBig,
                         "unexpected close code");
        failed = true;
        failed_code = e.code;
        break;
      }
      if (e.kind == WsEvent::Kind::kClose) break;
      if (e.kind == WsEvent::Kind::kText) {
        imp::fuzz::Check(e.payload.size() <= kMaxMessage && IsValidUtf8(e.payload),
                         "text beyond the limit or not UTF-8");
        CheckOp(e.payload);
      }
      if (e.kind == WsEvent::Kind::kPing || e.kind == WsEvent::Kind::kPong) {
        imp::fuzz::Check(e.payload.size() <= 125, "control payload over 125 bytes");
      }
    }
    imp::fuzz::Check(decoder.buffered() <= kMaxMessage + 14 + chunk, "decoder buffers too much");
  }
  return 0;
}
