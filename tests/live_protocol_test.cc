// imp_live's client-message side without sockets (tools/live): RFC 6455 frames and the
// decoder's limits, the HTTP upgrade request and its accept key, the foxglove.websocket.v1 ops;
// hostile inputs get an error, never a crash or a read past the input.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "live/foxglove_protocol.h"
#include "live/http_request.h"
#include "live/ws_codec.h"

namespace imp::live {
namespace {

using Kind = WsEvent::Kind;

/// A client frame: masked with `key`, FIN as given, payload length encoded minimally.
std::vector<std::uint8_t> ClientFrame(std::uint8_t opcode, const std::string& payload,
                                      bool fin = true, std::uint32_t key = 0x37fa213d) {
  std::vector<std::uint8_t> f;
  f.push_back(static_cast<std::uint8_t>((fin ? 0x80 : 0) | opcode));
  const std::uint64_t n = payload.size();
  if (n < 126) {
    f.push_back(static_cast<std::uint8_t>(0x80 | n));
  } else if (n <= 0xFFFF) {
    f.push_back(0x80 | 126);
    f.push_back(static_cast<std::uint8_t>(n >> 8));
    f.push_back(static_cast<std::uint8_t>(n));
  } else {
    f.push_back(0x80 | 127);
    for (int i = 7; i >= 0; --i) f.push_back(static_cast<std::uint8_t>(n >> (8 * i)));
  }
  const std::uint8_t k[4] = {static_cast<std::uint8_t>(key >> 24),
                             static_cast<std::uint8_t>(key >> 16),
                             static_cast<std::uint8_t>(key >> 8), static_cast<std::uint8_t>(key)};
  f.insert(f.end(), k, k + 4);
  for (std::size_t i = 0; i < payload.size(); ++i) {
    f.push_back(static_cast<std::uint8_t>(payload[i]) ^ k[i & 3]);
  }
  return f;
}

WsEvent Decode(const std::vector<std::uint8_t>& bytes, std::size_t max = 1 << 16) {
  WsDecoder d(max);
  d.Feed(bytes.data(), bytes.size());
  return d.Next();
}

TEST(WsCodecTest, RfcExampleMaskedHelloDecodes) {
  // RFC 6455 §5.7: a single-frame masked text message "Hello".
  const std::vector<std::uint8_t> frame = {0x81, 0x85, 0x37, 0xfa, 0x21, 0x3d,
                                           0x7f, 0x9f, 0x4d, 0x51, 0x58};
  const WsEvent e = Decode(frame);
  EXPECT_EQ(e.kind, Kind::kText);
  EXPECT_EQ(e.payload, "Hello");
}

TEST(WsCodecTest, ServerFramesAreUnmaskedWithMinimalLengths) {
  EXPECT_EQ(EncodeFrame(WsOpcode::kText, "Hello"),
            (std::vector<std::uint8_t>{0x81, 0x05, 'H', 'e', 'l', 'l', 'o'}));
  const auto medium = EncodeFrame(WsOpcode::kBinary, std::string(256, 'x'));
  ASSERT_EQ(medium.size(), 4u + 256u);
  EXPECT_EQ(medium[1], 126);
  EXPECT_EQ(medium[2], 1);
  EXPECT_EQ(medium[3], 0);
  const auto large = EncodeFrame(WsOpcode::kBinary, std::string(70000, 'x'));
  ASSERT_EQ(large.size(), 10u + 70000u);
  EXPECT_EQ(large[1], 127);
  EXPECT_EQ((large[7] << 16) | (large[8] << 8) | large[9], 70000);
}

TEST(WsCodecTest, ByteByByteFeedGivesTheSameMessages) {
  std::vector<std::uint8_t> stream = ClientFrame(0x1, "first");
  const auto second = ClientFrame(0x2, std::string(300, '\x7f'));
  stream.insert(stream.end(), second.begin(), second.end());
  WsDecoder d(1 << 16);
  std::vector<WsEvent> events;
  for (std::uint8_t b : stream) {
    d.Feed(&b, 1);
    for (WsEvent e = d.Next(); e.kind != Kind::kNeedMore; e = d.Next()) events.push_back(e);
  }
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].payload, "first");
  EXPECT_EQ(events[1].kind, Kind::kBinary);
  EXPECT_EQ(events[1].payload.size(), 300u);
  EXPECT_EQ(d.buffered(), 0u);
}

TEST(WsCodecTest, FragmentsAreJoinedAndPingsMayInterleave) {
  std::vector<std::uint8_t> s = ClientFrame(0x1, "Hel", false);
  const auto ping = ClientFrame(0x9, "p");
  const auto last = ClientFrame(0x0, "lo", true);
  s.insert(s.end(), ping.begin(), ping.end());
  s.insert(s.end(), last.begin(), last.end());
  WsDecoder d(1 << 16);
  d.Feed(s.data(), s.size());
  const WsEvent a = d.Next();
  EXPECT_EQ(a.kind, Kind::kPing);
  EXPECT_EQ(a.payload, "p");
  const WsEvent b = d.Next();
  EXPECT_EQ(b.kind, Kind::kText);
  EXPECT_EQ(b.payload, "Hello");
}

TEST(WsCodecTest, ManyEmptyFragmentsNeitherRecurseNorFail) {
  std::vector<std::uint8_t> s = ClientFrame(0x2, "", false);
  for (int i = 0; i < 200000; ++i) {
    const auto f = ClientFrame(0x0, "", false);
    s.insert(s.end(), f.begin(), f.end());
  }
  const auto end = ClientFrame(0x0, "x", true);
  s.insert(s.end(), end.begin(), end.end());
  const WsEvent e = Decode(s);
  EXPECT_EQ(e.kind, Kind::kBinary);
  EXPECT_EQ(e.payload, "x");
}

TEST(WsCodecTest, CloseCarriesCodeAndReason) {
  const WsEvent e = Decode(ClientFrame(0x8, std::string("\x03\xe8") + "bye"));
  EXPECT_EQ(e.kind, Kind::kClose);
  EXPECT_EQ(e.code, 1000);
  EXPECT_EQ(e.payload, "bye");
  EXPECT_EQ(Decode(ClientFrame(0x8, "")).code, 1005);
}

struct HostileFrame {
  const char* what;
  std::vector<std::uint8_t> bytes;
  std::uint16_t code;
};

TEST(WsCodecTest, HostileFramesAreProtocolErrorsWithTheRightCode) {
  std::vector<std::uint8_t> unmasked = {0x81, 0x02, 'h', 'i'};
  std::vector<std::uint8_t> rsv = ClientFrame(0x1, "x");
  rsv[0] |= 0x40;
  std::vector<std::uint8_t> huge = {0x82, 0xFF, 0x7F, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  std::vector<std::uint8_t> top_bit = {0x82, 0xFF, 0x80, 0, 0, 0, 0, 0, 0, 1};
  std::vector<std::uint8_t> not_minimal = {0x82, 0xFE, 0x00, 0x05, 0, 0, 0, 0, 1, 2, 3, 4, 5};
  const std::vector<HostileFrame> cases = {
      {"unmasked", unmasked, close_code::kProtocolError},
      {"reserved bit", rsv, close_code::kProtocolError},
      {"opcode 3", ClientFrame(0x3, "x"), close_code::kProtocolError},
      {"opcode 0xB", ClientFrame(0xB, "x"), close_code::kProtocolError},
      {"stray continuation", ClientFrame(0x0, "x"), close_code::kProtocolError},
      {"fragmented ping", ClientFrame(0x9, "x", false), close_code::kProtocolError},
      {"long ping", ClientFrame(0x9, std::string(126, 'x')), close_code::kProtocolError},
      {"1-byte close", ClientFrame(0x8, "\x03"), close_code::kProtocolError},
      {"close code 999", ClientFrame(0x8, "\x03\xe7"), close_code::kProtocolError},
      {"bad UTF-8 text", ClientFrame(0x1, "\xc0\xaf"), close_code::kInvalidPayload},
      {"surrogate", ClientFrame(0x1, "\xed\xa0\x80"), close_code::kInvalidPayload},
      {"too big", ClientFrame(0x2, std::string(2000, 'x')), close_code::kTooBig},
      {"2^63-1 bytes announced", huge, close_code::kTooBig},
      {"64-bit top bit", top_bit, close_code::kProtocolError},
      {"16-bit length of 5", not_minimal, close_code::kProtocolError},
  };
  for (const HostileFrame& c : cases) {
    const WsEvent e = Decode(c.bytes, 1000);
    EXPECT_EQ(e.kind, Kind::kError) << c.what;
    EXPECT_EQ(e.code, c.code) << c.what << ": " << e.payload;
  }
}

TEST(WsCodecTest, OversizeIsRefusedFromTheHeaderAloneAndAcrossFragments) {
  // Only the 10-byte header of a 1 GiB frame: refused before any payload arrives.
  std::vector<std::uint8_t> header = {0x82, 0xFF, 0, 0, 0, 0, 0x40, 0, 0, 0};
  EXPECT_EQ(Decode(header, 1 << 16).code, close_code::kTooBig);
  std::vector<std::uint8_t> s = ClientFrame(0x1, std::string(600, 'a'), false);
  const auto more = ClientFrame(0x0, std::string(600, 'a'), true);
  s.insert(s.end(), more.begin(), more.end());
  EXPECT_EQ(Decode(s, 1000).code, close_code::kTooBig);
}

TEST(WsCodecTest, AfterAnErrorTheDecoderStaysFailed) {
  WsDecoder d(100);
  const std::vector<std::uint8_t> bad = {0x81, 0x01, 'x'};
  d.Feed(bad.data(), bad.size());
  EXPECT_EQ(d.Next().kind, Kind::kError);
  const auto good = ClientFrame(0x1, "ok");
  d.Feed(good.data(), good.size());
  EXPECT_EQ(d.Next().kind, Kind::kError);
}

TEST(WsCodecTest, RandomBytesNeverCrash) {
  std::mt19937 rng(7);
  for (int round = 0; round < 2000; ++round) {
    std::vector<std::uint8_t> bytes(rng() % 64);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    WsDecoder d(256);
    d.Feed(bytes.data(), bytes.size());
    for (int i = 0; i < 64 && d.Next().kind != Kind::kNeedMore; ++i) {
    }
  }
}

TEST(Utf8Test, AcceptsWellFormedRefusesMalformed) {
  EXPECT_TRUE(IsValidUtf8("ξ(t) f_e τ 𝄞"));
  EXPECT_FALSE(IsValidUtf8("\xe2\x82"));          // truncated
  EXPECT_FALSE(IsValidUtf8("\xf4\x90\x80\x80"));  // beyond U+10FFFF
  EXPECT_FALSE(IsValidUtf8("\xe0\x80\x80"));      // overlong
  EXPECT_FALSE(IsValidUtf8("\xff"));
}

constexpr const char* kUpgrade =
    "GET /?x=1 HTTP/1.1\r\nHost: 127.0.0.1:8765\r\nUpgrade: websocket\r\n"
    "Connection: keep-alive, Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
    "Sec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: foo, foxglove.websocket.v1\r\n\r\n";

TEST(HttpRequestTest, UpgradeRequestIsParsedAndAcceptedAsInTheRfc) {
  const HttpParse p = ParseHttpRequest(kUpgrade);
  ASSERT_EQ(p.status, HttpParse::Status::kComplete) << p.error;
  EXPECT_TRUE(p.request.websocket);
  EXPECT_EQ(p.request.target, "/");
  EXPECT_EQ(p.request.subprotocols, (std::vector<std::string>{"foo", kSubprotocol}));
  EXPECT_EQ(p.head_bytes, std::string(kUpgrade).size());
  // RFC 6455 §1.3's example key and accept value.
  EXPECT_EQ(WebSocketAccept("dGhlIHNhbXBsZSBub25jZQ=="), "s3pPLMBiTxaQ9kYGzzhZRbK+xOo=");
  const std::string r = UpgradeResponse(p.request, kSubprotocol);
  EXPECT_NE(r.find("101 Switching Protocols"), std::string::npos);
  EXPECT_NE(r.find("Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n"), std::string::npos);
}

TEST(HttpRequestTest, IncompleteUntilTheBlankLine) {
  const std::string head(kUpgrade);
  EXPECT_EQ(ParseHttpRequest(head.substr(0, head.size() - 2)).status,
            HttpParse::Status::kIncomplete);
}

TEST(HttpRequestTest, PlainGetIsNotAnUpgrade) {
  const HttpParse p = ParseHttpRequest("GET /live.js HTTP/1.1\r\nHost: x\r\n\r\n");
  ASSERT_EQ(p.status, HttpParse::Status::kComplete);
  EXPECT_FALSE(p.request.websocket);
  EXPECT_EQ(StaticFileName(p.request.target), "live.js");
}

TEST(HttpRequestTest, BadRequestsGetTheirStatus) {
  const std::vector<std::pair<std::string, int>> cases = {
      {"POST / HTTP/1.1\r\n\r\n", 405},
      {"GET / HTTP/2\r\n\r\n", 400},
      {"GET  / HTTP/1.1\r\n\r\n", 400},
      {"GET x HTTP/1.1\r\n\r\n", 400},
      {"GET / HTTP/1.1\r\nno colon\r\n\r\n", 400},
      {"GET / HTTP/1.1\r\nBad Name: v\r\n\r\n", 400},
      {"GET / HTTP/1.1\r\nX: \xff\r\n\r\n", 400},
      {"GET / HTTP/1.1\r\nUpgrade: websocket\r\nConnection: upgrade\r\n"
       "Sec-WebSocket-Version: 8\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n\r\n",
       426},
      {"GET / HTTP/1.1\r\nUpgrade: websocket\r\nConnection: upgrade\r\n"
       "Sec-WebSocket-Version: 13\r\nSec-WebSocket-Key: short\r\n\r\n",
       400},
      {"GET / HTTP/1.1\r\nUpgrade: websocket\r\nSec-WebSocket-Version: 13\r\n\r\n", 400},
      {"GET / HTTP/1.1\r\nX: " + std::string(kMaxRequestHeadBytes, 'a'), 431},
  };
  for (const auto& [text, status] : cases) {
    const HttpParse p = ParseHttpRequest(text);
    EXPECT_EQ(p.status, HttpParse::Status::kBad) << text;
    EXPECT_EQ(p.http_status, status) << text;
  }
}

TEST(HttpRequestTest, OnlyPlainFileNamesAreServed) {
  EXPECT_EQ(StaticFileName("/"), "index.html");
  EXPECT_EQ(StaticFileName("/cdr.js"), "cdr.js");
  for (const char* t :
       {"/../etc/passwd", "/a/b.js", "/.hidden", "/a..js", "/%2e%2e", "//x", "/a\\b", ""}) {
    EXPECT_FALSE(StaticFileName(t).has_value()) << t;
  }
}

TEST(ClientOpTest, SubscribeAndUnsubscribe) {
  const ClientOp s = ParseClientOp(
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":4294967295,"channelId":1}]})");
  ASSERT_EQ(s.kind, ClientOp::Kind::kSubscribe) << s.error;
  ASSERT_EQ(s.subscribe.size(), 2u);
  EXPECT_EQ(s.subscribe[0].channel_id, 3u);
  EXPECT_EQ(s.subscribe[1].id, 4294967295u);
  const ClientOp u = ParseClientOp(R"({"op":"unsubscribe","subscriptionIds":[0,7]})");
  ASSERT_EQ(u.kind, ClientOp::Kind::kUnsubscribe);
  EXPECT_EQ(u.unsubscribe, (std::vector<std::uint32_t>{0, 7}));
}

TEST(ClientOpTest, HostileOpsAreInvalidWithAReason) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  for (const std::string& text : std::vector<std::string>{
           "", "{", "[]", "42", R"({"op":1})", R"({"op":"advertise","channels":[]})",
           R"({"op":"subscribe"})", R"({"op":"subscribe","subscriptions":{}})",
           R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})",
           R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})",
           R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":1}]})",
           R"({"op":"subscribe","subscriptions":[{"id":"1","channelId":1}]})",
           R"({"op":"subscribe","subscriptions":[5]})",
           R"({"op":"unsubscribe","subscriptionIds":[true]})", deep,
           "{\"op\":\"\x01\x02" + std::string(1000, 'x') + "\"}"}) {
    const ClientOp op = ParseClientOp(text);
    EXPECT_EQ(op.kind, ClientOp::Kind::kInvalid) << text.substr(0, 80);
    EXPECT_FALSE(op.error.empty());
    EXPECT_LT(op.error.size(), 200u);
  }
}

TEST(FoxgloveMessagesTest, AdvertiseAndStatusFollowTheSpec) {
  const auto j = nlohmann::json::parse(
      AdvertiseJson({{7, "imp/joint_state", "imp_msgs::JointState", "module imp_msgs {};"}}));
  EXPECT_EQ(j["op"], "advertise");
  const auto& c = j["channels"][0];
  EXPECT_EQ(c["id"], 7);
  EXPECT_EQ(c["encoding"], "cdr");
  EXPECT_EQ(c["schemaEncoding"], "omgidl");
  EXPECT_EQ(c["schemaName"], "imp_msgs::JointState");
  const auto s = nlohmann::json::parse(StatusJson(StatusLevel::kError, "bad \xff byte"));
  EXPECT_EQ(s["level"], 2);
  const auto info = nlohmann::json::parse(ServerInfoJson("imp_live", {{"l1_m", "0.45"}}, "abc"));
  EXPECT_EQ(info["metadata"]["l1_m"], "0.45");
  EXPECT_TRUE(info["capabilities"].empty());
}

TEST(FoxgloveMessagesTest, MessageDataPrefixIsLittleEndian) {
  std::uint8_t p[kMessageDataPrefix];
  WriteMessageDataPrefix(0x04030201u, 0x0807060504030201ull, p);
  const std::uint8_t expected[] = {1, 1, 2, 3, 4, 1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(std::vector<std::uint8_t>(p, p + 13),
            std::vector<std::uint8_t>(expected, expected + 13));
}

}  // namespace
}  // namespace imp::live
