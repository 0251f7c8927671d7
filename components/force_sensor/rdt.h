#pragma once
// ATI Net F/T Raw Data Transfer (RDT) over UDP, the wire format only (no sockets, no DDS): the
// 8-byte request a client sends to the box (port 49152) and the 36-byte record the box streams
// back, both big-endian. Counts ↔ N and N·m through the calibration's counts per unit.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "imp/types.h"

namespace imp::rdt {

constexpr std::uint16_t kRequestHeader = 0x1234;
constexpr std::uint16_t kDefaultPort = 49152;
constexpr std::size_t kRequestBytes = 8;
constexpr std::size_t kRecordBytes = 36;

/// RDT commands (uint16 of the request).
enum class Command : std::uint16_t {
  kStop = 0x0000,            ///< stop streaming
  kStartRealTime = 0x0002,   ///< stream one record per sample, newest first (drop-old)
  kStartBuffered = 0x0003,   ///< stream records in bursts, none dropped inside the box
  kSetSoftwareBias = 0x0042  ///< take the current reading as the zero
};
/// True for the commands above; any other value is not a command of this driver.
bool IsKnownCommand(std::uint16_t value);

/// One request; `sample_count` 0 streams until a stop.
struct Request {
  Command command = Command::kStop;
  std::uint32_t sample_count = 0;
};

/// One streamed record: sequence numbers, the box's status word and the six gauges in counts.
struct Record {
  std::uint32_t rdt_sequence = 0;  ///< record index in this stream: 1 for the first after a start
  std::uint32_t ft_sequence = 0;   ///< the box's internal sample counter since power-up
  std::uint32_t status = 0;        ///< system status word; 0: healthy
  std::array<std::int32_t, 6> counts{};  ///< Fx, Fy, Fz, Tx, Ty, Tz [counts]
};

std::array<std::uint8_t, kRequestBytes> EncodeRequest(const Request& r);
/// The request in `data`, or empty when it is not 8 bytes, its header is not 0x1234 or its
/// command unknown.
std::optional<Request> DecodeRequest(const std::uint8_t* data, std::size_t size);

std::array<std::uint8_t, kRecordBytes> EncodeRecord(const Record& r);
/// The record in `data`, or empty when it is not exactly 36 bytes.
std::optional<Record> DecodeRecord(const std::uint8_t* data, std::size_t size);

/// Calibration of one sensor: counts per N of force and per N·m of torque (the box's calibration
/// page gives them as cfgcpf and cfgcpt).
struct Calibration {
  double counts_per_force = 1e6;
  double counts_per_torque = 1e6;
};

/// Counts → (fx, fy, fz [N], tx, ty, tz [N·m]).
Vec6 ToWrench(const std::array<std::int32_t, 6>& counts, const Calibration& c);
/// (N, N·m) → counts, rounded to nearest and clamped to the int32 range (a non-finite value
/// becomes the clamp limit of its sign, NaN 0); what the emulated box's gauges produce.
std::array<std::int32_t, 6> ToCounts(const Vec6& wrench, const Calibration& c);

}  // namespace imp::rdt
