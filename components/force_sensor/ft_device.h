#pragma once
// The hardware side of force_sensor: a six-axis F/T device streaming samples. A driver for a
// real box implements this (netft_device.h: ATI Net F/T over RDT); so does the client of the
// simulated plant's sensor (plant_ft_device.h). The process picks one by `force_sensor.device`.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "imp/types.h"

namespace imp {

/// One reading with the device's own counter and time.
struct FtSample {
  std::uint64_t seq = 0;  ///< the device's sample counter (plant: header.seq; Net F/T: ft_sequence)
  /// Sample time [s] on the device's clock: the plant's simulated time; a Net F/T has no clock
  /// in RDT, so there it is the arrival time (CLOCK_MONOTONIC).
  double t_s = 0.0;
  std::uint64_t arrival_ns = 0;  ///< CLOCK_MONOTONIC arrival in this process
  Vec6 raw = Vec6::Zero();       ///< fx, fy, fz [N], tx, ty, tz [N·m], sensor frame
  std::uint32_t status = 0;      ///< the device's status word (0: healthy)
  std::uint64_t delivered = 0;   ///< samples delivered up to this one (WaitNext's `seen`)
};

/// What the device has seen since it was created.
struct FtDeviceStatus {
  bool streaming = false;
  std::uint64_t samples = 0;  ///< samples delivered (Latest/WaitNext can return them)
  std::uint64_t lost = 0;     ///< samples the device sent that never came
  std::uint64_t refused = 0;  ///< arrived but unusable: duplicate, late, corrupt, error bit
  std::uint64_t duplicated = 0, reordered = 0, malformed = 0, status_errors = 0;
  std::uint64_t restarts = 0;         ///< the device restarted (its counters went back)
  std::uint64_t deadline_missed = 0;  ///< transport deadline events (plant: DDS), 0 elsewhere
  std::uint32_t last_status = 0;      ///< status word of the newest record
};

class ForceTorqueDevice {
 public:
  virtual ~ForceTorqueDevice() = default;
  /// What it is, for logs and the readiness report ("Net F/T at 10.0.0.5:49152").
  virtual std::string Describe() const = 0;
  /// True once it can deliver (the plant's writer matched; a socket is always ready).
  virtual bool Ready() = 0;
  /// Asks the device to stream (idempotent); Stop asks it to stop.
  virtual void Start() = 0;
  virtual void Stop() = 0;
  /// Zeroes the device's own reading (Net F/T: software bias). False: the device has none, and
  /// force_sensor's start-up bias (bias_samples) is the only one.
  virtual bool Bias() = 0;
  /// The newest sample, if any has arrived.
  virtual std::optional<FtSample> Latest() = 0;
  /// Waits up to `timeout` for a sample newer than the `seen`-th delivered; returns the newest
  /// if one came (its `delivered` is the `seen` of the next call).
  virtual std::optional<FtSample> WaitNext(std::uint64_t seen,
                                           std::chrono::nanoseconds timeout) = 0;
  virtual FtDeviceStatus Status() = 0;
};

}  // namespace imp
