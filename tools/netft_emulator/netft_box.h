#pragma once
// The emulated ATI Net F/T box, without sockets: what it answers to each RDT request and which
// datagrams it sends for each new sensor sample, with the faults asked for. Time is the caller's
// (the emulator: wall seconds since the plant's first sample; tests: their own). The process
// around it (netft_emulator_main.cc) moves datagrams and DDS samples.

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "force_sensor/rdt.h"

namespace imp::tools {

/// A fault switched on at `at_s` for `for_s` (< 0: to the end), in the box's time [s].
struct TimedFault {
  double at_s = -1;  ///< < 0: never
  double for_s = -1;
  bool ActiveAt(double t_s) const {
    return at_s >= 0 && t_s >= at_s && (for_s < 0 || t_s < at_s + for_s);
  }
};

struct BoxFaults {
  double drop_percent = 0;       ///< each record lost with this probability
  double duplicate_percent = 0;  ///< each record sent twice with this probability
  double reorder_percent = 0;    ///< each record held back and sent after the next one
  TimedFault stall;              ///< sends nothing (the box is frozen)
  TimedFault saturate;           ///< every gauge reads beyond full scale, with the sign it had
  TimedFault error;              ///< the status word has `error_bits` set
  std::uint32_t error_bits = 0x80000000u;
  double restart_at_s = -1;     ///< the box reboots: silent, then streams only when asked again
  double restart_down_s = 0.1;  ///< how long the reboot takes
  std::uint32_t seed = 1;
};

struct BoxConfig {
  rdt::Calibration calibration;
  Vec6 full_scale = (Vec6() << 130, 130, 400, 10, 10, 10).finished();  ///< N, N·m (Gamma, Table 2)
  BoxFaults faults;
};

/// What the box did, for its log line and the tests.
struct BoxCounters {
  std::uint64_t requests = 0, bad_requests = 0, biases = 0;
  std::uint64_t records = 0;  ///< records made (rdt_sequence advanced)
  std::uint64_t sent = 0, dropped = 0, duplicated = 0, reordered = 0, stalled = 0;
  std::uint64_t restarts = 0;
};

class NetFtBox {
 public:
  using Datagram = std::array<std::uint8_t, rdt::kRecordBytes>;
  explicit NetFtBox(const BoxConfig& config);

  /// One datagram from the client at time `t_s`; true if it was a valid request.
  bool OnRequest(const std::uint8_t* data, std::size_t size, double t_s);
  /// The sensor's sample at time `t_s`: the datagrams to send now, in order, into `out`.
  void OnSample(double t_s, const Vec6& wrench, std::vector<Datagram>* out);

  bool streaming() const { return streaming_; }
  const BoxCounters& counters() const { return counters_; }

 private:
  bool Down(double t_s) const;
  BoxConfig config_;
  std::mt19937 random_;
  std::uniform_real_distribution<double> percent_{0.0, 100.0};
  bool streaming_ = false;
  bool restarted_ = false;
  std::uint32_t remaining_ = 0;  ///< records still to send (sample_count; 0: endless)
  bool endless_ = true;
  std::uint32_t rdt_sequence_ = 0;
  std::uint32_t ft_sequence_ = 0;  ///< samples since power-up
  std::array<std::int32_t, 6> bias_{};
  std::array<std::int32_t, 6> last_counts_{};
  bool holding_ = false;  ///< a record held back for reordering
  Datagram held_{};
  BoxCounters counters_;
};

}  // namespace imp::tools
