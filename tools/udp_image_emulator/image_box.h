#pragma once
// The I/O box of the UDP process image (docs/hardware.md) as a value: the plant's encoder
// samples in, input frames out; output frames in, the torque for the plant out; its status
// word, amplifier enable, watchdog and injectable faults. No sockets and no DDS: the emulator
// process moves the bytes, unit tests drive it directly.

#include <array>
#include <cstdint>
#include <optional>
#include <random>

#include "imp/signals.h"
#include "joint_io/udp_image/process_image.h"
#include "netft_emulator/netft_box.h"

namespace imp::tools {

/// The box's injectable faults; times T are seconds of box time (since the plant's first sample).
struct ImageFaults {
  std::uint32_t seed = 1;
  double drop_percent = 0;  ///< each input frame lost with this probability [%]
  TimedFault stall;         ///< no input frame at all (a frozen box or a pulled cable)
  TimedFault estop, amp_fault, encoder_error;  ///< the status word's fault bits
};

struct ImageBoxConfig {
  double counts_per_rad = 1048576 / 6.283185307179586;  ///< joint_io's counts_per_rev / 2π
  double watchdog_s = 0.05;  ///< enabled and no output frame for this long: amplifiers off
  ImageFaults faults;
};

/// What the box did, for its log line.
struct ImageBoxCounters {
  std::uint64_t samples = 0, sent = 0, dropped = 0, stalled = 0, status_frames = 0;
  std::uint64_t outputs = 0, bad_outputs = 0, stale_outputs = 0, watchdog_trips = 0;
  std::uint64_t disabled_outputs = 0;  ///< answers while the amplifiers were off (not applied)
};

class ImageBox {
 public:
  using Input = std::array<std::uint8_t, pi::kInputSize>;
  /// The torque the amplifiers apply to plant sample `plant_seq`.
  struct Torque {
    std::uint64_t plant_seq = 0;
    Vec2 tau_Nm = Vec2::Zero();
  };

  explicit ImageBox(const ImageBoxConfig& config);

  /// The plant's encoders latched at box time t_s: the input frame to send, if not lost.
  std::optional<Input> OnSample(double t_s, std::uint64_t plant_seq, const JointReading& r);
  /// A status-only frame (the cycle is not running yet: no plant sample so far).
  Input StatusFrame(double t_s);
  /// A datagram from the host at box time t_s. The torque for the newest plant sample if it
  /// answers the last input frame sent with the amplifiers on; none for a frame that is not an
  /// output frame, a hello, one answering an older input frame (the host is behind), or one
  /// while the amplifiers are off (their brakes hold the arm).
  std::optional<Torque> OnOutput(const std::uint8_t* data, std::size_t size, double t_s);
  /// The watchdog at box time t_s.
  void Tick(double t_s);

  std::uint16_t status(double t_s) const;
  bool enabled() const { return enabled_; }
  const ImageBoxCounters& counters() const { return counters_; }

 private:
  std::uint16_t ActiveFaults(double t_s) const;

  ImageBoxConfig config_;
  std::mt19937 random_;
  std::uniform_real_distribution<double> percent_{0.0, 100.0};
  std::uint32_t seq_ = 0;                   ///< input frames made (sent or lost)
  std::uint32_t last_sent_ = 0;             ///< sequence of the last input frame put on the wire
  std::uint32_t echo_ = 0;                  ///< sequence of the last output frame received
  std::optional<std::uint64_t> plant_seq_;  ///< the newest plant sample latched
  std::uint16_t latched_ = 0;  ///< fault bits latched until a fault reset with the cause gone
  bool enabled_ = false;
  bool reset_was_set_ = false;
  double last_output_s_ = 0;
  ImageBoxCounters counters_;
};

}  // namespace imp::tools
