#pragma once
// Lost samples per topic and per source, from header.seq (which increases by one per sample of
// each writer): a jump from s to s + k (k > 1) counts k - 1 lost samples.

#include <cstdint>
#include <map>
#include <string>

namespace imp::record {

/// Counts sequence gaps of one topic, per source (header.source).
class LossCounter {
 public:
  /// Accounts for one received sample of `source` with sequence number `seq`.
  void Add(const std::string& source, std::uint64_t seq);
  /// Lost samples of the topic (all sources).
  std::uint64_t lost() const { return lost_; }
  /// Samples whose seq did not exceed the previous one of their source (duplicates, restarts).
  std::uint64_t out_of_order() const { return out_of_order_; }
  /// Lost samples per source.
  const std::map<std::string, std::uint64_t>& lost_by_source() const { return by_source_; }

 private:
  std::map<std::string, std::uint64_t> last_;
  std::map<std::string, std::uint64_t> by_source_;
  std::uint64_t lost_ = 0;
  std::uint64_t out_of_order_ = 0;
};

}  // namespace imp::record
