#pragma once
// The hardware side of joint_io: encoders in, amplifier torques out. A driver for a real motion
// card implements this; so does the client of the simulated plant (plant_device.h).

#include <chrono>
#include <cstdint>
#include <optional>

#include "joint_io/joint_io.h"

namespace imp {

/// One encoder sample with the device's sequence number and sample time.
struct DeviceSample {
  std::uint64_t seq = 0;
  double t_s = 0.0;
  JointReading reading;
  bool valid = true;  ///< False: a corrupt (non-finite, absurd) reading that must not be used.
};

class JointDevice {
 public:
  virtual ~JointDevice() = default;
  /// The newest sample, if any has arrived.
  virtual std::optional<DeviceSample> Latest() = 0;
  /// Waits up to `timeout` for a sample newer than the `seen`-th; returns it if one came.
  virtual std::optional<DeviceSample> WaitNext(std::uint64_t seen,
                                               std::chrono::nanoseconds timeout) = 0;
  /// Number of samples received so far.
  virtual std::uint64_t received() = 0;
  /// Sends the (already saturated) torque answering sample `seq` to the amplifiers.
  virtual void Apply(std::uint64_t seq, const Vec2& tau_Nm) = 0;
};

}  // namespace imp
