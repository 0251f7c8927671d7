#pragma once
// Wall clock: whether force_sensor publishes the device's newest sample this period. A sample is
// published (held, like a zero-order hold over a lost datagram) while it is younger than
// stale_after; older, the device is stale and nothing is published, so that the controller's
// own age check (input_guard, max_age_periods) sees the silence and reacts. Pure.

#include <cstdint>

namespace imp {

struct FreshnessDecision {
  bool publish = false;       ///< the sample is fresh enough to publish
  bool new_sample = false;    ///< it arrived since the last period
  bool became_stale = false;  ///< first period of a stale spell (log it)
  bool recovered = false;     ///< first fresh period after a stale spell
};

class FtFreshness {
 public:
  explicit FtFreshness(std::uint64_t stale_after_ns) : stale_after_ns_(stale_after_ns) {}
  /// `arrival_ns`: the newest sample's arrival (CLOCK_MONOTONIC); `now_ns` the period's time.
  FreshnessDecision Judge(std::uint64_t arrival_ns, std::uint64_t now_ns);
  bool stale() const { return stale_; }

 private:
  std::uint64_t stale_after_ns_;
  std::uint64_t last_arrival_ns_ = 0;
  bool stale_ = false;
};

}  // namespace imp
