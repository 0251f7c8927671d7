#pragma once
// Latency samples [µs] kept in preallocated storage; percentiles computed on demand.

#include <cstddef>
#include <vector>

namespace imp::runtime {

struct LatencySummary {
  std::size_t count = 0;
  double p50_us = 0, p99_us = 0, max_us = 0;
};

class LatencyStats {
 public:
  /// Keeps at most `capacity` samples (later ones still update max and count).
  explicit LatencyStats(std::size_t capacity);
  void Add(double us);
  LatencySummary Summary() const;

 private:
  std::vector<double> samples_;
  std::size_t count_ = 0;
  double max_us_ = 0;
};

}  // namespace imp::runtime
