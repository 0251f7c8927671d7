#include "force_sensor/ft_freshness.h"

namespace imp {

FreshnessDecision FtFreshness::Judge(std::uint64_t arrival_ns, std::uint64_t now_ns) {
  FreshnessDecision d;
  d.new_sample = arrival_ns != last_arrival_ns_;
  last_arrival_ns_ = arrival_ns;
  const bool fresh = now_ns < arrival_ns || now_ns - arrival_ns <= stale_after_ns_;
  d.publish = fresh;
  d.became_stale = !fresh && !stale_;
  d.recovered = fresh && stale_;
  stale_ = !fresh;
  return d;
}

}  // namespace imp
