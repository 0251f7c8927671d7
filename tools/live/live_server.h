#pragma once
// The network side of imp_live: a TCP server on one port that serves the page's files over
// plain HTTP GET and speaks foxglove.websocket.v1 (RFC 6455 underneath) to every client that
// upgrades. No DDS here: Publish() is what the DDS callbacks call.
//
// Threads: Publish() runs on the caller's (middleware) thread and only copies the sample into
// the bounded queue of each client subscribed to its channel (full queue: the sample is dropped
// for that client and counted); one I/O thread of the server does all socket work (accept, read,
// parse, write) with non-blocking sockets and poll(2), so a slow or hostile client never blocks
// a publisher.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "live/foxglove_protocol.h"

namespace imp::live {

/// How the server listens and what it allows.
struct LiveServerOptions {
  std::string bind_address = "127.0.0.1";       ///< IPv4 address to listen on
  int port = 8765;                              ///< TCP port; 0: any free port (see port())
  std::string web_dir;                          ///< folder of the page's files ("" serves none)
  std::string name = "imp_live";                ///< serverInfo name
  std::map<std::string, std::string> metadata;  ///< serverInfo metadata
  std::size_t max_clients = 16;                 ///< beyond: HTTP 503
  std::size_t max_queue_bytes = 4u << 20;       ///< per client, frames waiting to be sent
  std::size_t max_queue_messages = 4096;        ///< per client
  std::size_t max_client_message_bytes = 64u << 10;  ///< larger client messages: close 1009
  double drop_report_period_s = 1.0;  ///< status "dropped ..." to a client at most this often
};

/// Counters of one client, or of all clients together.
struct ClientCounters {
  std::uint64_t sent = 0;     ///< messageData frames queued for the socket
  std::uint64_t dropped = 0;  ///< messageData frames dropped because the queue was full
};

/// Counters of the server since it started.
struct LiveServerStats {
  std::size_t clients = 0;          ///< WebSocket clients connected now
  std::uint64_t connections = 0;    ///< WebSocket clients accepted in all
  std::uint64_t http_requests = 0;  ///< plain GETs answered
  std::uint64_t rejected = 0;       ///< connections refused or closed for a protocol error
  ClientCounters total;             ///< over every client, past and present
};

/// The listening socket, its connections and their queues; see the top of this file.
class LiveServer {
 public:
  /// Binds and listens (throws imp::Error naming the address on failure) and starts the I/O
  /// thread.
  LiveServer(std::vector<Channel> channels, LiveServerOptions options);
  /// Closes every connection (close code 1001) and joins the I/O thread.
  ~LiveServer();
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;

  /// The port listened on.
  int port() const { return port_; }
  /// True when some client is subscribed to `channel_id` (lets the caller skip serialising).
  bool Wanted(std::uint32_t channel_id) const;
  /// Queues one CDR sample of `channel_id` for every client subscribed to it. Never blocks on
  /// the network; thread-safe.
  void Publish(std::uint32_t channel_id, std::uint64_t receive_time_ns, const std::uint8_t* cdr,
               std::size_t size);
  LiveServerStats Stats() const;

 private:
  struct Client;
  void Run();
  void Accept();
  void ReadFrom(Client& c);
  void HandleHttp(Client& c);
  void HandleWebSocket(Client& c);
  void HandleText(Client& c, const std::string& text);
  void FlushTo(Client& c);
  void SendControl(Client& c, std::vector<std::uint8_t> frame);
  void SendStatus(Client& c, StatusLevel level, const std::string& message);
  void CloseWebSocket(Client& c, std::uint16_t code, const std::string& reason);
  void Periodic();
  void Remove(std::size_t index);
  void Wake();

  std::vector<Channel> channels_;
  std::map<std::uint32_t, std::size_t> channel_index_;  // id -> index in channels_
  LiveServerOptions options_;
  int listen_fd_ = -1;
  int wake_fd_ = -1;
  int port_ = 0;
  std::string session_id_;

  mutable std::mutex mutex_;  // clients_' queues and subscriptions, stats_
  std::vector<std::unique_ptr<Client>> clients_;
  std::vector<std::atomic<int>> subscribers_;  // per channel index
  LiveServerStats stats_;

  std::atomic<bool> stop_{false};
  std::atomic<bool> wake_pending_{false};
  std::thread io_;
};

}  // namespace imp::live
