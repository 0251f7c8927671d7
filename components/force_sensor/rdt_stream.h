#pragma once
// The order of an RDT stream as the driver receives it over UDP: which records to use, and what
// the sequence numbers say was lost, duplicated, reordered, or that the box restarted.
// Pure (no sockets); allocation-free.

#include <cstdint>

#include "force_sensor/rdt.h"

namespace imp::rdt {

/// What became of one record.
enum class Verdict {
  kAccepted,     ///< newer than every record so far, status healthy: use it
  kDuplicate,    ///< a record already received (same rdt_sequence)
  kLate,         ///< arrived after a newer one (reordered): too old to use
  kStatusError,  ///< in order, but the status word has an error bit of the mask set
};
const char* VerdictName(Verdict v);

/// Counts over the stream's lifetime (across restarts).
struct StreamCounters {
  std::uint64_t received = 0;       ///< records taken
  std::uint64_t accepted = 0;       ///< kAccepted
  std::uint64_t lost = 0;           ///< gaps in rdt_sequence not (yet) filled by a late record
  std::uint64_t duplicated = 0;     ///< kDuplicate
  std::uint64_t reordered = 0;      ///< kLate
  std::uint64_t status_errors = 0;  ///< kStatusError
  std::uint64_t restarts = 0;       ///< the box restarted: ft_sequence went back at a new stream
};

class RdtStream {
 public:
  /// `error_mask`: the status bits that make a record unusable. `window`: how far back (in
  /// records) a late record is still told from a duplicate; further back is a new stream.
  explicit RdtStream(std::uint32_t error_mask = 0xFFFFFFFFu, std::uint32_t window = 64);

  /// The driver (re)sent a start request: the box numbers the new stream's records from 1.
  void NewStream();
  Verdict Take(const Record& r);
  const StreamCounters& counters() const { return counters_; }
  /// True once per restart of the box seen since the last call.
  bool TakeRestart();

 private:
  std::uint32_t error_mask_, window_;
  bool in_stream_ = false;    ///< a record of the current stream was taken
  bool have_ft_ = false;      ///< a record was ever taken (newest_ft_ is meaningful)
  std::uint32_t newest_ = 0;  ///< highest rdt_sequence of the current stream
  std::uint32_t newest_ft_ = 0;
  std::uint64_t seen_ = 0;  ///< bit i: record newest_ − i was received (i < 64)
  bool restart_pending_ = false;
  StreamCounters counters_;
};

}  // namespace imp::rdt
