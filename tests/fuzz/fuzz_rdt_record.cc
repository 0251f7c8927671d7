// libFuzzer harness: the Net F/T driver's response path on arbitrary datagrams — the RDT record
// parser, the stream's order judgement and the counts → N / N·m conversion (force_sensor/rdt.h,
// rdt_stream.h), as NetFtDevice runs them on each datagram it receives.
//
// Input: one byte of options (error mask, a NewStream every k datagrams), then datagrams, each a
// length byte (0..255) and that many bytes (a short tail is the last datagram).
// Invariants: a datagram parses iff it is exactly 36 bytes, and then encodes back to the same
// bytes; every parsed record gets exactly one verdict (accepted + duplicated + late + status
// errors = taken); an accepted record never has an error bit of the mask; a duplicate of the
// record just accepted is refused; the wrench of any record is finite and within
// 2^31 / counts-per-unit.

#include <cmath>
#include <cstdint>
#include <cstring>

#include "force_sensor/rdt.h"
#include "force_sensor/rdt_stream.h"
#include "fuzz_support.h"

using namespace imp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint32_t mask = (data[0] & 1) ? 0xFFFFFFFFu : 0x80000000u;
  const int restart_every = (data[0] >> 1) % 8;  // 0: never
  rdt::RdtStream stream(mask);
  const rdt::Calibration calibration{1e6, 1e3};
  std::size_t at = 1;
  int taken = 0;
  while (at < size) {
    const std::size_t length = std::min<std::size_t>(data[at], size - at - 1);
    const std::uint8_t* datagram = data + at + 1;
    at += 1 + length;
    const std::optional<rdt::Record> r = rdt::DecodeRecord(datagram, length);
    fuzz::Check(r.has_value() == (length == rdt::kRecordBytes), "parsed iff 36 bytes");
    if (!r) continue;
    const auto bytes = rdt::EncodeRecord(*r);
    fuzz::Check(std::memcmp(bytes.data(), datagram, rdt::kRecordBytes) == 0, "round trip");
    if (restart_every > 0 && ++taken % restart_every == 0) stream.NewStream();
    const rdt::Verdict v = stream.Take(*r);
    if (v == rdt::Verdict::kAccepted) {
      fuzz::Check((r->status & mask) == 0, "accepted a record with an error bit");
      fuzz::Check(stream.Take(*r) == rdt::Verdict::kDuplicate, "a repeat was not refused");
    }
    const Vec6 w = rdt::ToWrench(r->counts, calibration);
    fuzz::Check(w.allFinite(), "wrench not finite");
    fuzz::Check(w.head<3>().cwiseAbs().maxCoeff() <= 2147.483648 &&
                    w.tail<3>().cwiseAbs().maxCoeff() <= 2147483.648,
                "wrench beyond the counts' range");
    const rdt::StreamCounters& c = stream.counters();
    fuzz::Check(c.accepted + c.duplicated + c.reordered + c.status_errors == c.received,
                "a record without exactly one verdict");
  }
  return 0;
}
