#include "force_sensor/rdt_stream.h"

#include <algorithm>

namespace imp::rdt {

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kAccepted:
      return "accepted";
    case Verdict::kDuplicate:
      return "duplicate";
    case Verdict::kLate:
      return "late (reordered)";
    case Verdict::kStatusError:
      return "status error";
  }
  return "?";
}

RdtStream::RdtStream(std::uint32_t error_mask, std::uint32_t window)
    : error_mask_(error_mask),
      window_(std::min<std::uint32_t>(std::max<std::uint32_t>(window, 1), 64)) {}

void RdtStream::NewStream() { in_stream_ = false; }

bool RdtStream::TakeRestart() {
  const bool r = restart_pending_;
  restart_pending_ = false;
  return r;
}

Verdict RdtStream::Take(const Record& r) {
  ++counters_.received;
  // Differences of wrapping 32-bit counters, signed: -1 is "one behind".
  const auto ahead = static_cast<std::int32_t>(r.rdt_sequence - newest_);
  const bool new_stream =
      !in_stream_ || (ahead < 0 && -static_cast<std::int64_t>(ahead) >= window_);
  if (new_stream) {
    // A box numbers a stream from 1 and its samples from 0 at power-up: ft_sequence behind the
    // last one seen means it restarted (a stall or our own re-start keeps counting on).
    if (have_ft_ && static_cast<std::int32_t>(r.ft_sequence - newest_ft_) < 0) {
      ++counters_.restarts;
      restart_pending_ = true;
    }
    // Records 1 .. rdt_sequence − 1 of this stream never came. Far beyond: a record of the
    // stream before our re-start, still in flight; nothing is known about what was lost.
    if (!in_stream_ && r.rdt_sequence > 1 && r.rdt_sequence <= window_) {
      counters_.lost += r.rdt_sequence - 1;
    }
    in_stream_ = true;
    newest_ = r.rdt_sequence;
    seen_ = 1;
  } else if (ahead > 0) {
    const auto gap = static_cast<std::uint32_t>(ahead);
    counters_.lost += gap - 1;
    seen_ = gap >= 64 ? 1 : (seen_ << gap) | 1;
    newest_ = r.rdt_sequence;
  } else {
    const auto back = static_cast<std::uint32_t>(-static_cast<std::int64_t>(ahead));
    const std::uint64_t bit = back < 64 ? std::uint64_t{1} << back : 0;
    if (ahead == 0 || (seen_ & bit) != 0) {
      ++counters_.duplicated;
      return Verdict::kDuplicate;
    }
    seen_ |= bit;
    if (counters_.lost > 0) --counters_.lost;  // the gap it left is filled after all
    ++counters_.reordered;
    return Verdict::kLate;
  }
  have_ft_ = true;
  newest_ft_ = r.ft_sequence;
  if ((r.status & error_mask_) != 0) {
    ++counters_.status_errors;
    return Verdict::kStatusError;
  }
  ++counters_.accepted;
  return Verdict::kAccepted;
}

}  // namespace imp::rdt
