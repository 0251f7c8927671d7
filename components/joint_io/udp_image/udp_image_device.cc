// libimp_joint_device_udp_image.so: the joint device plug-in for an I/O box speaking the UDP
// process image of docs/hardware.md (process_image.h), through the C ABI of
// joint_io/joint_device_abi.h. No thread of its own: each call drains the socket of the box's
// input frames (one per box cycle) on joint_io's real-time thread, and each torque joint_io
// writes goes back at once as an output frame answering the newest one.
//
// Params (joint_io.device.params): address (the box, IPv4; default 127.0.0.1), port (its UDP
// port; default 34980), counts_per_rev (encoder counts per joint revolution; default 1048576),
// check_timeout_ms (how long the self-check waits for the box; default 1000).

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

#include "joint_io/joint_device_abi.h"
#include "joint_io/udp_image/process_image.h"
#include "joint_io/udp_image/sequence_window.h"

namespace pi = imp::pi;

struct ImpJointDevice {
  ImpJointDeviceHost host{};
  int fd = -1;
  sockaddr_in box{};
  std::string describe;
  double counts_per_rad = 0;
  int check_timeout_ms = 1000;

  bool any_frame = false;  // a frame of the box came (cyclic or status-only)
  std::uint16_t last_status = 0;
  std::optional<pi::InputFrame> latest;  // newest cyclic frame
  std::uint64_t latest_seq = 0;          // its sequence, unwrapped to 64 bits
  std::uint64_t received = 0;            // cyclic frames delivered
  imp::pi::SequenceWindow window;
  std::uint64_t malformed = 0, status_frames = 0;

  std::uint32_t out_seq = 0;
  std::uint16_t control = 0;
};

namespace {

using Device = ImpJointDevice;
constexpr double kTwoPi = 6.283185307179586;

void Log(const Device& d, const std::string& line) {
  if (d.host.log != nullptr) d.host.log(d.host.log_context, line.c_str());
}

void Send(Device& d, std::uint32_t echo, const double tau_Nm[2]) {
  pi::OutputFrame f;
  f.seq = ++d.out_seq;
  f.echo = echo;
  f.torque_uNm = {pi::TorqueToSetpoint(tau_Nm[0]), pi::TorqueToSetpoint(tau_Nm[1])};
  f.control = d.control;
  const auto bytes = pi::Encode(f);
  sendto(d.fd, bytes.data(), bytes.size(), MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&d.box),
         sizeof(d.box));
}

// Takes every datagram waiting on the socket (none: returns at once).
void Drain(Device* d) {
  std::uint8_t buffer[128];
  for (;;) {
    const ssize_t n = recv(d->fd, buffer, sizeof(buffer), MSG_TRUNC | MSG_DONTWAIT);
    if (n < 0) return;
    const std::size_t size = static_cast<std::size_t>(n);
    const auto frame = pi::DecodeInput(buffer, size <= sizeof(buffer) ? size : 0);
    if (!frame) {
      ++d->malformed;
      continue;
    }
    d->any_frame = true;
    d->last_status = frame->status;
    if ((frame->status & pi::kOperational) == 0) {
      ++d->status_frames;
    } else if (const auto seq = d->window.Accept(frame->seq)) {
      d->latest = *frame;
      d->latest_seq = *seq;
      ++d->received;
    }
  }
}

// Drains the socket until `done()` or `deadline` (waiting in poll between datagrams).
template <typename Done>
bool DrainUntil(Device* d, std::chrono::steady_clock::time_point deadline, Done done) {
  for (;;) {
    Drain(d);
    if (done()) return true;
    const auto left = std::chrono::duration_cast<std::chrono::microseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{d->fd, POLLIN, 0};
    const timespec wait{static_cast<time_t>(left.count() / 1000000),
                        static_cast<long>(left.count() % 1000000) * 1000};
    ppoll(&p, 1, &wait, nullptr);
  }
}

std::uint32_t Faults(std::uint16_t status) {
  std::uint32_t f = 0;
  if ((status & pi::kEstop) != 0) f |= IMP_JOINT_FAULT_ESTOP;
  if ((status & pi::kAmpFault) != 0) f |= IMP_JOINT_FAULT_AMPLIFIER;
  if ((status & (pi::kEncoder1Error | pi::kEncoder2Error)) != 0) f |= IMP_JOINT_FAULT_ENCODER;
  if ((status & pi::kWatchdog) != 0) f |= IMP_JOINT_FAULT_LINK;
  return f;
}

// The newest cyclic frame as a sample.
void ToSample(const Device& d, ImpJointSample* out) {
  const pi::InputFrame& f = *d.latest;
  out->seq = d.latest_seq;
  out->t_s = static_cast<double>(f.time_ns) * 1e-9;
  for (int i = 0; i < 2; ++i) {
    out->q_rad[i] = f.position_counts[i] / d.counts_per_rad;
    out->qd_rad_s[i] = f.velocity_counts_s[i] / d.counts_per_rad;
  }
  out->flags = IMP_JOINT_SAMPLE_VALID |
               ((f.status & pi::kVelocityValid) != 0 ? IMP_JOINT_SAMPLE_HAS_VELOCITY : 0u);
  out->faults = Faults(f.status);
  out->received = d.received;
}

bool Number(const char* text, double lo, double hi, double* out) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (text[0] == '\0' || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) return false;
  *out = v;
  return true;
}

Device* Create(const ImpJointDeviceHost* host, const ImpJointDeviceParam* params, std::size_t count,
               char* error, std::size_t error_size) {
  std::string address = "127.0.0.1";
  double port = 34980, counts_per_rev = 1048576, check_ms = 1000;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string key = params[i].key;
    const char* v = params[i].value;
    bool ok = true;
    if (key == "address") {
      address = v;
      in_addr a{};
      ok = inet_pton(AF_INET, v, &a) == 1;
      if (!ok) std::snprintf(error, error_size, "address: '%s' is not an IPv4 address", v);
    } else if (key == "port") {
      ok = Number(v, 1, 65535, &port) && port == std::floor(port);
      if (!ok) std::snprintf(error, error_size, "port: expected 1..65535, got '%s'", v);
    } else if (key == "counts_per_rev") {
      ok = Number(v, 1, 1e9, &counts_per_rev);
      if (!ok) std::snprintf(error, error_size, "counts_per_rev: expected 1..1e9, got '%s'", v);
    } else if (key == "check_timeout_ms") {
      ok = Number(v, 1, 10000, &check_ms);
      if (!ok) std::snprintf(error, error_size, "check_timeout_ms: expected 1..10000, got '%s'", v);
    }
    if (!ok) return nullptr;
  }
  auto* d = new Device;
  if (host != nullptr) d->host = *host;
  d->counts_per_rad = counts_per_rev / kTwoPi;
  d->check_timeout_ms = static_cast<int>(check_ms);
  d->box.sin_family = AF_INET;
  d->box.sin_port = htons(static_cast<std::uint16_t>(port));
  inet_pton(AF_INET, address.c_str(), &d->box.sin_addr);
  d->describe = "UDP process image at " + address + ":" + std::to_string(static_cast<int>(port));
  // Connected: only the box's datagrams come in.
  d->fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (d->fd < 0 ||
      connect(d->fd, reinterpret_cast<const sockaddr*>(&d->box), sizeof(d->box)) != 0) {
    std::snprintf(error, error_size, "socket to %s: %s", d->describe.c_str(), std::strerror(errno));
    if (d->fd >= 0) close(d->fd);
    delete d;
    return nullptr;
  }
  return d;
}

void Destroy(Device* d) {
  char line[256];
  std::snprintf(line, sizeof(line),
                "%s: frames=%llu lost=%llu late=%llu malformed=%llu status_frames=%llu "
                "last_status=0x%04x",
                d->describe.c_str(), static_cast<unsigned long long>(d->received),
                static_cast<unsigned long long>(d->window.lost()),
                static_cast<unsigned long long>(d->window.late()),
                static_cast<unsigned long long>(d->malformed),
                static_cast<unsigned long long>(d->status_frames), d->last_status);
  Log(*d, line);
  close(d->fd);
  delete d;
}

int SelfCheck(Device* d, char* error, std::size_t error_size) {
  const double zero[2] = {0, 0};
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(d->check_timeout_ms);
  // A hello (amplifiers off, no setpoint) every 100 ms tells the box where to send.
  while (!d->any_frame) {
    Send(*d, 0, zero);
    const auto next = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
    if (DrainUntil(d, std::min(next, deadline), [&] { return d->any_frame; })) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      std::snprintf(error, error_size, "%s: no frame from the box in %d ms", d->describe.c_str(),
                    d->check_timeout_ms);
      return 1;
    }
  }
  const std::uint32_t faults = Faults(d->last_status);
  if (faults != 0) {
    std::snprintf(error, error_size, "%s: the box reports status 0x%04x (%s%s%s%s)",
                  d->describe.c_str(), d->last_status,
                  (faults & IMP_JOINT_FAULT_ESTOP) ? "e-stop " : "",
                  (faults & IMP_JOINT_FAULT_AMPLIFIER) ? "amplifier fault " : "",
                  (faults & IMP_JOINT_FAULT_ENCODER) ? "encoder error " : "",
                  (faults & IMP_JOINT_FAULT_LINK) ? "watchdog " : "");
    return 1;
  }
  return 0;
}

int Ready(Device* d) {
  Drain(d);
  return d->any_frame ? 1 : 0;
}

int Enable(Device* d, int on) {
  const double zero[2] = {0, 0};
  // Enabling also resets faults whose cause is gone (the reset is an edge: sent once).
  d->control = on != 0 ? (pi::kEnable | pi::kFaultReset) : 0;
  Send(*d, 0, zero);
  d->control = on != 0 ? pi::kEnable : 0;
  return 0;
}

int Latest(Device* d, ImpJointSample* out) {
  Drain(d);
  if (!d->latest) return 0;
  ToSample(*d, out);
  return 1;
}

int WaitNext(Device* d, std::uint64_t seen, std::int64_t timeout_ns, ImpJointSample* out) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::nanoseconds(timeout_ns);
  if (!DrainUntil(d, deadline, [&] { return d->received > seen; })) return 0;
  ToSample(*d, out);
  return 1;
}

void WriteTorque(Device* d, std::uint64_t seq, const double tau_Nm[2]) {
  Send(*d, static_cast<std::uint32_t>(seq), tau_Nm);  // the box's own 32-bit sequence
}

std::uint64_t TransportMissed(Device* d) { return d->window.lost(); }

void Describe(Device* d, char* text, std::size_t size) {
  std::snprintf(text, size, "%s", d->describe.c_str());
}

constexpr const char* kParams[] = {"address", "port", "counts_per_rev", "check_timeout_ms",
                                   nullptr};

const ImpJointDeviceApi kApi = {IMP_JOINT_DEVICE_ABI_VERSION,
                                sizeof(ImpJointDeviceApi),
                                "udp_image",
                                kParams,
                                Create,
                                Destroy,
                                SelfCheck,
                                Ready,
                                Enable,
                                Latest,
                                WaitNext,
                                WriteTorque,
                                TransportMissed,
                                Describe};

}  // namespace

extern "C" {
__attribute__((visibility("default"))) std::uint32_t imp_joint_device_abi_version(void) {
  return IMP_JOINT_DEVICE_ABI_VERSION;
}
__attribute__((visibility("default"))) const ImpJointDeviceApi* imp_joint_device_api(void) {
  return &kApi;
}
}
