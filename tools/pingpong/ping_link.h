#pragma once
// One side of imp_dds_pingpong's round trip on one vendor's own API: JointState out on
// `imp_bench/joint_state`, JointCommand back on `imp_bench/joint_command`, loopback only, with the
// wall clock's periodic QoS (deploy/config/qos.yaml) written out here by hand, so that nothing of
// this project's transport sits in the path being measured.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace imp::pingpong {

/// Which side a process is: the pinger publishes JointState and reads JointCommand, the echo
/// the other way round.
enum class Side { kPing, kEcho };

/// The wall clock's periodic QoS class at one period: best effort, keep last 1, deadline two
/// periods, liveliness manual by topic with a lease of ten periods.
struct PeriodicQos {
  std::chrono::nanoseconds period{2'500'000};
  std::chrono::nanoseconds deadline() const { return 2 * period; }
  std::chrono::nanoseconds lease() const { return 10 * period; }
};

/// Called on the middleware's thread with the sequence and stamp [ns, CLOCK_MONOTONIC] of what
/// arrived: a JointState's header (echo side), or the JointState a JointCommand answers (ping).
using OnArrival = std::function<void(std::uint64_t seq, std::uint64_t stamp_ns)>;

/// A participant with one writer and one reader on the two topics.
class PingLink {
 public:
  virtual ~PingLink() = default;
  /// True once our writer has matched the other side's reader and our reader its writer.
  virtual bool Matched() = 0;
  /// Writes a JointState (ping side) or a JointCommand answering (seq, stamp_ns) (echo side).
  virtual void Send(std::uint64_t seq, std::uint64_t stamp_ns) = 0;
};

/// Fast DDS 2.9 (DomainParticipantFactory, UDPv4 on 127.0.0.1 only, no shared memory).
std::unique_ptr<PingLink> MakeFastDdsLink(int domain, Side side, const PeriodicQos& qos,
                                          OnArrival on_arrival);
/// Cyclone DDS 0.10 (its C API, 127.0.0.1 only, no multicast, no shared memory).
std::unique_ptr<PingLink> MakeCycloneLink(int domain, Side side, const PeriodicQos& qos,
                                          OnArrival on_arrival);

}  // namespace imp::pingpong
