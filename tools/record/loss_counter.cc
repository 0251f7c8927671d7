#include "record/loss_counter.h"

namespace imp::record {

void LossCounter::Add(const std::string& source, std::uint64_t seq) {
  auto [it, first] = last_.try_emplace(source, seq);
  std::uint64_t& lost_here = by_source_[source];
  if (first) return;
  if (seq > it->second) {
    const std::uint64_t gap = seq - it->second - 1;
    lost_ += gap;
    lost_here += gap;
    it->second = seq;
  } else {
    ++out_of_order_;
  }
}

}  // namespace imp::record
