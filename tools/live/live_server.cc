#include "live/live_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <fstream>
#include <random>
#include <sstream>

#include "imp/error.h"
#include "live/http_request.h"
#include "live/ws_codec.h"
#include "runtime/log.h"

namespace imp::live {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kHttpHeadTimeout = std::chrono::seconds(10);
constexpr auto kCloseTimeout = std::chrono::seconds(2);

std::string SessionId() {
  std::random_device rd;
  std::ostringstream s;
  s << std::hex << rd() << rd();
  return s.str();
}

}  // namespace

/// One TCP connection: first an HTTP request, then (after an upgrade) a WebSocket.
struct LiveServer::Client {
  Client(int fd_, std::string peer_, std::size_t max_message, std::size_t channels)
      : fd(fd_), peer(std::move(peer_)), decoder(max_message), subscription_of(channels, -1) {}

  // I/O thread only.
  int fd;
  std::string peer;
  bool websocket = false;
  bool closing = false;  // close after `out` is sent
  Clock::time_point since = Clock::now();
  Clock::time_point closing_since;
  std::string head;
  WsDecoder decoder;
  std::vector<std::uint8_t> out;
  std::size_t out_sent = 0;
  std::uint64_t reported_dropped = 0;
  Clock::time_point last_report = Clock::now();

  // Under LiveServer::mutex_.
  std::deque<std::vector<std::uint8_t>> queue;
  std::size_t queue_bytes = 0;
  std::vector<std::int64_t> subscription_of;        // per channel index: subscription id or -1
  std::map<std::uint32_t, std::size_t> channel_of;  // subscription id -> channel index
  ClientCounters counters;
};

LiveServer::LiveServer(std::vector<Channel> channels, LiveServerOptions options)
    : channels_(std::move(channels)),
      options_(std::move(options)),
      session_id_(SessionId()),
      subscribers_(channels_.size()) {
  for (std::size_t i = 0; i < channels_.size(); ++i) channel_index_[channels_[i].id] = i;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(options_.port));
  if (inet_pton(AF_INET, options_.bind_address.c_str(), &addr.sin_addr) != 1) {
    throw Error("--bind " + options_.bind_address + ": not an IPv4 address");
  }
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw Error(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listen_fd_, 16) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_fd_);
    throw Error(options_.bind_address + ":" + std::to_string(options_.port) +
                ": cannot listen: " + why);
  }
  socklen_t len = sizeof addr;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) {
    ::close(listen_fd_);
    throw Error(std::string("eventfd: ") + std::strerror(errno));
  }
  io_ = std::thread([this] { Run(); });
}

LiveServer::~LiveServer() {
  stop_ = true;
  Wake();
  if (io_.joinable()) io_.join();
  for (auto& c : clients_) ::close(c->fd);
  ::close(listen_fd_);
  ::close(wake_fd_);
}

bool LiveServer::Wanted(std::uint32_t channel_id) const {
  const auto it = channel_index_.find(channel_id);
  return it != channel_index_.end() && subscribers_[it->second].load() > 0;
}

void LiveServer::Wake() {
  if (!wake_pending_.exchange(true)) {
    const std::uint64_t one = 1;
    [[maybe_unused]] const auto n = ::write(wake_fd_, &one, sizeof one);
  }
}

void LiveServer::Publish(std::uint32_t channel_id, std::uint64_t receive_time_ns,
                         const std::uint8_t* cdr, std::size_t size) {
  const auto it = channel_index_.find(channel_id);
  if (it == channel_index_.end()) return;
  const std::size_t channel = it->second;
  bool wake = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& c : clients_) {
      const std::int64_t sub = c->subscription_of[channel];
      if (sub < 0) continue;
      const std::size_t payload = kMessageDataPrefix + size;
      std::uint8_t header[10];
      const std::size_t header_size = EncodeFrameHeader(WsOpcode::kBinary, payload, header);
      if (c->queue.size() >= options_.max_queue_messages ||
          c->queue_bytes + header_size + payload > options_.max_queue_bytes) {
        ++c->counters.dropped;
        ++stats_.total.dropped;
        continue;
      }
      std::vector<std::uint8_t> frame(header_size + payload);
      std::memcpy(frame.data(), header, header_size);
      WriteMessageDataPrefix(static_cast<std::uint32_t>(sub), receive_time_ns,
                             frame.data() + header_size);
      if (size > 0) std::memcpy(frame.data() + header_size + kMessageDataPrefix, cdr, size);
      wake |= c->queue.empty();
      c->queue_bytes += frame.size();
      c->queue.push_back(std::move(frame));
      ++c->counters.sent;
      ++stats_.total.sent;
    }
  }
  if (wake) Wake();
}

LiveServerStats LiveServer::Stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  LiveServerStats s = stats_;
  s.clients = 0;
  for (const auto& c : clients_) s.clients += c->websocket ? 1 : 0;
  return s;
}

void LiveServer::Run() {
  std::vector<pollfd> fds;
  auto last_periodic = Clock::now();
  while (!stop_) {
    fds.clear();
    fds.push_back({wake_fd_, POLLIN, 0});
    fds.push_back({listen_fd_, POLLIN, 0});
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto& c : clients_) {
        const bool pending = c->out_sent < c->out.size() || !c->queue.empty();
        fds.push_back({c->fd, static_cast<short>(POLLIN | (pending ? POLLOUT : 0)), 0});
      }
    }
    const int n = ::poll(fds.data(), fds.size(), 200);
    if (n < 0 && errno != EINTR) {
      runtime::Log(runtime::LogLevel::kError, options_.name,
                   std::string("poll: ") + std::strerror(errno));
      break;
    }
    if (fds[0].revents & POLLIN) {
      std::uint64_t count;
      [[maybe_unused]] const auto r = ::read(wake_fd_, &count, sizeof count);
      wake_pending_ = false;
    }
    // Clients first (fds[2 + i] is clients_[i]); accepting may append to clients_.
    const std::size_t polled = fds.size() - 2;
    for (std::size_t i = 0; i < polled && i < clients_.size(); ++i) {
      Client& c = *clients_[i];
      const short ev = fds[2 + i].revents;
      if (ev & (POLLIN | POLLHUP | POLLERR)) ReadFrom(c);
      FlushTo(c);
    }
    if (fds[1].revents & POLLIN) Accept();
    if (Clock::now() - last_periodic >= std::chrono::milliseconds(200)) {
      Periodic();
      last_periodic = Clock::now();
    }
    for (std::size_t i = clients_.size(); i-- > 0;) {
      Client& c = *clients_[i];
      const bool drained = c.out_sent >= c.out.size();
      if (c.fd < 0 || (c.closing && drained) ||
          (c.closing && Clock::now() - c.closing_since > kCloseTimeout)) {
        Remove(i);
      }
    }
  }
  // Going away: a close frame to every WebSocket client, sent as far as the socket takes it.
  for (auto& c : clients_) {
    if (c->fd < 0 || !c->websocket) continue;
    const auto frame = EncodeClose(close_code::kGoingAway, "imp_live stops");
    [[maybe_unused]] const auto r =
        ::send(c->fd, frame.data(), frame.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
  }
}

void LiveServer::Accept() {
  for (;;) {
    sockaddr_in addr{};
    socklen_t len = sizeof addr;
    const int fd = ::accept4(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len,
                             SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;  // EAGAIN: no more; other errors: the next poll tries again
    char ip[INET_ADDRSTRLEN] = "?";
    ::inet_ntop(AF_INET, &addr.sin_addr, ip, sizeof ip);
    const std::string peer = std::string(ip) + ":" + std::to_string(ntohs(addr.sin_port));
    if (clients_.size() >= options_.max_clients) {
      const std::string r = HttpResponse(503, "text/plain", "too many clients\n");
      [[maybe_unused]] const auto n = ::send(fd, r.data(), r.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
      ::close(fd);
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.rejected;
      continue;
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    auto c =
        std::make_unique<Client>(fd, peer, options_.max_client_message_bytes, channels_.size());
    std::lock_guard<std::mutex> lock(mutex_);
    clients_.push_back(std::move(c));
  }
}

void LiveServer::ReadFrom(Client& c) {
  if (c.fd < 0 || c.closing) {
    // Still drain what a closing peer sends, so that its close does not reset our last frames.
    std::uint8_t sink[4096];
    if (c.fd >= 0 && ::recv(c.fd, sink, sizeof sink, MSG_DONTWAIT) == 0) c.out_sent = c.out.size();
    return;
  }
  std::uint8_t buf[16384];
  const ssize_t n = ::recv(c.fd, buf, sizeof buf, MSG_DONTWAIT);
  if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
    c.closing = true;
    c.closing_since = Clock::now();
    c.out_sent = c.out.size();  // the peer is gone: nothing more to send
    return;
  }
  if (n < 0) return;
  if (!c.websocket) {
    c.head.append(reinterpret_cast<const char*>(buf), static_cast<std::size_t>(n));
    HandleHttp(c);
  } else {
    c.decoder.Feed(buf, static_cast<std::size_t>(n));
    HandleWebSocket(c);
  }
}

void LiveServer::HandleHttp(Client& c) {
  const HttpParse parse = ParseHttpRequest(c.head);
  if (parse.status == HttpParse::Status::kIncomplete) return;
  const auto finish = [&](const std::string& response) {
    c.out.insert(c.out.end(), response.begin(), response.end());
    c.closing = true;
    c.closing_since = Clock::now();
  };
  if (parse.status == HttpParse::Status::kBad) {
    runtime::Log(options_.name, c.peer + ": bad request (" + parse.error + ")");
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.rejected;
    }
    finish(HttpResponse(parse.http_status, "text/plain", parse.error + "\n"));
    return;
  }
  const HttpRequest& r = parse.request;
  if (!r.websocket) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.http_requests;
    }
    const auto name = StaticFileName(r.target);
    std::string body;
    bool found = false;
    if (name && !options_.web_dir.empty()) {
      std::ifstream file(options_.web_dir + "/" + *name, std::ios::binary);
      if (file) {
        std::ostringstream s;
        s << file.rdbuf();
        body = s.str();
        found = true;
      }
    }
    if (!found) {
      finish(HttpResponse(404, "text/plain", "not found\n"));
    } else {
      finish(HttpResponse(200, ContentTypeOf(*name), body));
    }
    return;
  }
  // A client that offers subprotocols must offer ours; one that offers none gets it anyway.
  bool offered = r.subprotocols.empty();
  for (const auto& p : r.subprotocols) offered |= p == kSubprotocol;
  if (!offered) {
    finish(HttpResponse(400, "text/plain",
                        std::string("subprotocol ") + kSubprotocol + " required\n"));
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.rejected;
    return;
  }
  const std::string upgrade = UpgradeResponse(r, r.subprotocols.empty() ? "" : kSubprotocol);
  c.out.insert(c.out.end(), upgrade.begin(), upgrade.end());
  const std::string rest = c.head.substr(parse.head_bytes);
  c.head.clear();
  c.head.shrink_to_fit();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    c.websocket = true;
    ++stats_.connections;
  }
  runtime::Log(options_.name, c.peer + ": WebSocket client connected");
  SendControl(c, EncodeFrame(WsOpcode::kText,
                             ServerInfoJson(options_.name, options_.metadata, session_id_)));
  SendControl(c, EncodeFrame(WsOpcode::kText, AdvertiseJson(channels_)));
  if (!rest.empty()) {
    c.decoder.Feed(reinterpret_cast<const std::uint8_t*>(rest.data()), rest.size());
    HandleWebSocket(c);
  }
}

void LiveServer::HandleWebSocket(Client& c) {
  for (;;) {
    WsEvent e = c.decoder.Next();
    switch (e.kind) {
      case WsEvent::Kind::kNeedMore:
        return;
      case WsEvent::Kind::kText:
        HandleText(c, e.payload);
        break;
      case WsEvent::Kind::kBinary:
        // Client publishing (binary opcode 0x01) and service calls are not capabilities here.
        SendStatus(c, StatusLevel::kError, "binary client messages are not supported");
        break;
      case WsEvent::Kind::kPing:
        SendControl(c, EncodeFrame(WsOpcode::kPong, e.payload));
        break;
      case WsEvent::Kind::kPong:
        break;
      case WsEvent::Kind::kClose:
        CloseWebSocket(c, e.code == 1005 ? close_code::kNormal : e.code, "");
        return;
      case WsEvent::Kind::kError:
        runtime::Log(options_.name, c.peer + ": protocol error, closing (" + e.payload + ")");
        {
          std::lock_guard<std::mutex> lock(mutex_);
          ++stats_.rejected;
        }
        CloseWebSocket(c, e.code, e.payload);
        return;
    }
    if (c.closing) return;
  }
}

void LiveServer::HandleText(Client& c, const std::string& text) {
  const ClientOp op = ParseClientOp(text);
  if (op.kind == ClientOp::Kind::kInvalid) {
    SendStatus(c, StatusLevel::kError, op.error);
    return;
  }
  std::vector<std::string> errors;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (op.kind == ClientOp::Kind::kSubscribe) {
      for (const Subscription& s : op.subscribe) {
        const auto ch = channel_index_.find(s.channel_id);
        if (ch == channel_index_.end()) {
          errors.push_back("subscribe: no channel " + std::to_string(s.channel_id));
        } else if (c.channel_of.count(s.id) != 0) {
          errors.push_back("subscribe: subscription id " + std::to_string(s.id) + " in use");
        } else if (c.subscription_of[ch->second] >= 0) {
          errors.push_back("subscribe: already subscribed to channel " +
                           std::to_string(s.channel_id));
        } else if (c.channel_of.size() >= kMaxSubscriptions) {
          errors.push_back("subscribe: too many subscriptions");
        } else {
          c.channel_of[s.id] = ch->second;
          c.subscription_of[ch->second] = s.id;
          ++subscribers_[ch->second];
        }
      }
    } else {
      for (std::uint32_t id : op.unsubscribe) {
        const auto it = c.channel_of.find(id);
        if (it == c.channel_of.end()) {
          errors.push_back("unsubscribe: no subscription " + std::to_string(id));
          continue;
        }
        c.subscription_of[it->second] = -1;
        --subscribers_[it->second];
        c.channel_of.erase(it);
      }
    }
  }
  for (const std::string& e : errors) SendStatus(c, StatusLevel::kError, e);
}

void LiveServer::SendControl(Client& c, std::vector<std::uint8_t> frame) {
  // A client that never reads but keeps asking (pings, bad ops) must not grow this buffer.
  if (c.out.size() - c.out_sent > options_.max_queue_bytes + (1u << 20)) {
    runtime::Log(options_.name, c.peer + ": does not read its replies, closing");
    c.out_sent = c.out.size();
    c.closing = true;
    c.closing_since = Clock::now();
    return;
  }
  c.out.insert(c.out.end(), frame.begin(), frame.end());
}

void LiveServer::SendStatus(Client& c, StatusLevel level, const std::string& message) {
  SendControl(c, EncodeFrame(WsOpcode::kText, StatusJson(level, message)));
}

void LiveServer::CloseWebSocket(Client& c, std::uint16_t code, const std::string& reason) {
  if (c.closing) return;
  SendControl(c, EncodeClose(code, reason));
  c.closing = true;
  c.closing_since = Clock::now();
}

void LiveServer::FlushTo(Client& c) {
  if (c.fd < 0) return;
  for (;;) {
    if (c.out_sent >= c.out.size()) {
      c.out.clear();
      c.out_sent = 0;
      if (c.closing || !c.websocket) return;
      std::deque<std::vector<std::uint8_t>> batch;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        batch.swap(c.queue);
        c.queue_bytes = 0;
      }
      if (batch.empty()) return;
      for (const auto& f : batch) c.out.insert(c.out.end(), f.begin(), f.end());
    }
    const ssize_t n = ::send(c.fd, c.out.data() + c.out_sent, c.out.size() - c.out_sent,
                             MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return;
      c.out_sent = c.out.size();  // broken pipe or reset: drop everything, close
      c.closing = true;
      c.closing_since = Clock::now();
      return;
    }
    c.out_sent += static_cast<std::size_t>(n);
  }
}

void LiveServer::Periodic() {
  const auto now = Clock::now();
  for (auto& p : clients_) {
    Client& c = *p;
    if (c.closing) continue;
    if (!c.websocket) {
      if (now - c.since > kHttpHeadTimeout) {
        c.closing = true;  // an unfinished request head: no answer
        c.closing_since = now;
        c.out_sent = c.out.size();
      }
      continue;
    }
    if (std::chrono::duration<double>(now - c.last_report).count() <
        options_.drop_report_period_s) {
      continue;
    }
    std::uint64_t dropped;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      dropped = c.counters.dropped;
    }
    if (dropped > c.reported_dropped) {
      SendStatus(c, StatusLevel::kWarning,
                 "imp_live dropped " + std::to_string(dropped - c.reported_dropped) +
                     " messages for this client (its queue was full); " + std::to_string(dropped) +
                     " since it connected");
      c.reported_dropped = dropped;
      c.last_report = now;
    }
  }
}

void LiveServer::Remove(std::size_t index) {
  std::unique_ptr<Client> c;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    c = std::move(clients_[index]);
    clients_.erase(clients_.begin() + static_cast<std::ptrdiff_t>(index));
    for (std::size_t ch = 0; ch < c->subscription_of.size(); ++ch) {
      if (c->subscription_of[ch] >= 0) --subscribers_[ch];
    }
  }
  if (c->websocket) {
    runtime::Log(options_.name, c->peer + ": WebSocket client left after " +
                                    std::to_string(c->counters.sent) + " messages, " +
                                    std::to_string(c->counters.dropped) + " dropped");
  }
  if (c->fd >= 0) ::close(c->fd);
}

}  // namespace imp::live
