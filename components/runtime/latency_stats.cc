#include "runtime/latency_stats.h"

#include <algorithm>

namespace imp::runtime {

LatencyStats::LatencyStats(std::size_t capacity) { samples_.reserve(capacity); }

void LatencyStats::Add(double us) {
  ++count_;
  max_us_ = std::max(max_us_, us);
  if (samples_.size() < samples_.capacity()) samples_.push_back(us);
}

LatencySummary LatencyStats::Summary() const {
  LatencySummary s;
  s.count = count_;
  s.max_us = max_us_;
  if (samples_.empty()) return s;
  std::vector<double> sorted = samples_;
  std::sort(sorted.begin(), sorted.end());
  auto at = [&](double q) { return sorted[static_cast<std::size_t>(q * (sorted.size() - 1))]; };
  s.p50_us = at(0.50);
  s.p99_us = at(0.99);
  return s;
}

}  // namespace imp::runtime
