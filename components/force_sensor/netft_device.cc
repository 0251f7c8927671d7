#include "force_sensor/netft_device.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "imp/error.h"

namespace imp {
namespace {

std::uint64_t NowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000000ULL +
         static_cast<std::uint64_t>(ts.tv_nsec);
}

constexpr int kPollMs = 5;  // how late a stop or a re-start may be noticed

}  // namespace

NetFtDevice::NetFtDevice(const NetFtConfig& config)
    : config_(config), stream_(config.status_error_mask) {
  sockaddr_in box{};
  box.sin_family = AF_INET;
  box.sin_port = htons(static_cast<std::uint16_t>(config.port));
  if (inet_pton(AF_INET, config.address.c_str(), &box.sin_addr) != 1) {
    throw Error("netft: address '" + config.address + "' is not an IPv4 address");
  }
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw Error(std::string("netft: socket: ") + std::strerror(errno));
  // Connected: only the box's datagrams are received, and sends need no address.
  if (connect(fd_, reinterpret_cast<const sockaddr*>(&box), sizeof(box)) != 0) {
    const std::string why = std::strerror(errno);
    close(fd_);
    throw Error("netft: cannot reach " + Describe() + ": " + why);
  }
  sockaddr_in local{};
  socklen_t len = sizeof(local);
  getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &len);
  local_port_ = ntohs(local.sin_port);
}

NetFtDevice::~NetFtDevice() {
  Stop();
  close(fd_);
}

std::string NetFtDevice::Describe() const {
  return "Net F/T at " + config_.address + ":" + std::to_string(config_.port);
}

void NetFtDevice::Send(rdt::Command command) {
  const auto bytes = rdt::EncodeRequest({command, 0});
  // A refused or lost request is repeated by the receiver while the box stays silent.
  [[maybe_unused]] const ssize_t n = send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
}

void NetFtDevice::Start() {
  if (running_.exchange(true)) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stream_.NewStream();
  }
  last_start_ns_ = NowNs();
  Send(rdt::Command::kStartRealTime);
  if (config_.bias_on_start) Send(rdt::Command::kSetSoftwareBias);
  receiver_ = std::thread([this] { Receive(); });
}

void NetFtDevice::Stop() {
  if (!running_.exchange(false)) return;
  Send(rdt::Command::kStop);
  receiver_.join();
}

bool NetFtDevice::Bias() {
  Send(rdt::Command::kSetSoftwareBias);
  return true;
}

void NetFtDevice::Receive() {
  std::uint8_t buffer[2 * rdt::kRecordBytes];
  while (running_) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, kPollMs) > 0) {
      // MSG_TRUNC: the datagram's real length, so that an over-long one is told from a record.
      const ssize_t n = recv(fd_, buffer, sizeof(buffer), MSG_TRUNC | MSG_DONTWAIT);
      if (n >= 0) Take(buffer, static_cast<std::size_t>(n), NowNs());
      // n < 0: ECONNREFUSED (no box listening yet) or EAGAIN; the re-start below retries.
    }
    const std::uint64_t now = NowNs();
    const auto silence = static_cast<std::uint64_t>(config_.restart_after_ms * 1e6);
    if (now - std::max(last_usable_ns_, last_start_ns_) > silence) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        stream_.NewStream();
      }
      last_start_ns_ = now;
      Send(rdt::Command::kStartRealTime);
    }
  }
}

void NetFtDevice::Take(const std::uint8_t* data, std::size_t size, std::uint64_t now_ns) {
  const std::optional<rdt::Record> record =
      size <= 2 * rdt::kRecordBytes ? rdt::DecodeRecord(data, size) : std::nullopt;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!record) {
      ++malformed_;
      return;
    }
    const rdt::Verdict v = stream_.Take(*record);
    if (v == rdt::Verdict::kDuplicate || v == rdt::Verdict::kLate) return;
    last_status_ = record->status;
    if (v != rdt::Verdict::kAccepted) return;
    FtSample s;
    s.seq = record->ft_sequence;
    s.t_s = static_cast<double>(now_ns) * 1e-9;
    s.arrival_ns = now_ns;
    s.raw = rdt::ToWrench(record->counts, config_.calibration);
    s.status = record->status;
    s.delivered = ++delivered_;
    latest_ = s;
  }
  last_usable_ns_ = now_ns;
  arrived_.notify_all();
}

std::optional<FtSample> NetFtDevice::Latest() {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

std::optional<FtSample> NetFtDevice::WaitNext(std::uint64_t seen,
                                              std::chrono::nanoseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!arrived_.wait_for(lock, timeout, [&] { return delivered_ > seen; })) return std::nullopt;
  return latest_;
}

FtDeviceStatus NetFtDevice::Status() {
  std::lock_guard<std::mutex> lock(mutex_);
  const rdt::StreamCounters& c = stream_.counters();
  FtDeviceStatus s;
  s.streaming = running_;
  s.samples = delivered_;
  s.lost = c.lost;
  s.duplicated = c.duplicated;
  s.reordered = c.reordered;
  s.malformed = malformed_;
  s.status_errors = c.status_errors;
  s.refused = c.duplicated + c.reordered + malformed_ + c.status_errors;
  s.restarts = c.restarts;
  s.last_status = last_status_;
  return s;
}

}  // namespace imp
