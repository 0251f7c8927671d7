#pragma once
// The UDP process image of docs/hardware.md ("The UDP process image"), byte by byte: the input
// frame an I/O box sends each cycle (encoder counts, velocities, status word) and the output
// frame the host answers with (torque setpoints, control word), both little-endian with
// sequence numbers and a CRC-32. The wire format only: no sockets, no timing.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace imp::pi {

constexpr std::uint16_t kMagic = 0x4950;  ///< "PI" on the wire: 0x50 0x49
constexpr std::uint8_t kVersion = 1;
constexpr std::uint8_t kInputType = 0x01;   ///< box → host
constexpr std::uint8_t kOutputType = 0x02;  ///< host → box
constexpr std::size_t kInputSize = 44;
constexpr std::size_t kOutputSize = 28;
constexpr double kTorqueUnitNm = 1e-6;  ///< Setpoints in µN·m.

/// Status word bits of the input frame.
enum Status : std::uint16_t {
  kOperational = 1u << 0,  ///< cyclic: encoders latched this cycle (else a status-only frame)
  kEnabled = 1u << 1,      ///< amplifiers enabled, following setpoints
  kEstop = 1u << 2,        ///< the emergency-stop chain is open
  kAmpFault = 1u << 3,     ///< an amplifier reports a fault
  kEncoder1Error = 1u << 4,
  kEncoder2Error = 1u << 5,
  kWatchdog = 1u << 6,       ///< no output frame for the box's watchdog time: amplifiers off
  kVelocityValid = 1u << 7,  ///< velocity fields are measured
};

/// Control word bits of the output frame.
enum Control : std::uint16_t {
  kEnable = 1u << 0,      ///< amplifiers on (0: off)
  kFaultReset = 1u << 1,  ///< clears latched faults whose cause is gone (edge 0 → 1)
};

/// Box → host, once per box cycle.
struct InputFrame {
  std::uint32_t seq = 0;      ///< the box's frame counter, +1 per frame (wraps)
  std::uint32_t echo = 0;     ///< sequence of the last output frame the box received (0 none)
  std::uint64_t time_ns = 0;  ///< the box's clock at the encoder latch [ns since power-up]
  std::array<std::int32_t, 2> position_counts{};
  std::array<std::int32_t, 2> velocity_counts_s{};  ///< [counts/s], if kVelocityValid
  std::uint16_t status = 0;
};

/// Host → box, one per input frame answered.
struct OutputFrame {
  std::uint32_t seq = 0;   ///< the host's frame counter
  std::uint32_t echo = 0;  ///< the input frame this answers (its seq; 0: none, e.g. a hello)
  std::array<std::int32_t, 2> torque_uNm{};  ///< setpoints [µN·m]
  std::uint16_t control = 0;
};

/// Why a datagram is not a frame.
enum class DecodeError { kNone, kSize, kMagic, kVersion, kType, kCrc, kReserved };
const char* DecodeErrorName(DecodeError e);

std::array<std::uint8_t, kInputSize> Encode(const InputFrame& f);
std::array<std::uint8_t, kOutputSize> Encode(const OutputFrame& f);

/// Parses `size` bytes as a frame; on failure `*error` says why (nullopt returned).
std::optional<InputFrame> DecodeInput(const std::uint8_t* data, std::size_t size,
                                      DecodeError* error = nullptr);
std::optional<OutputFrame> DecodeOutput(const std::uint8_t* data, std::size_t size,
                                        DecodeError* error = nullptr);

/// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320, init and final XOR 0xFFFFFFFF).
std::uint32_t Crc32(const std::uint8_t* data, std::size_t size);

/// Torque [N·m] → setpoint [µN·m], rounded and clamped to int32.
std::int32_t TorqueToSetpoint(double tau_Nm);

}  // namespace imp::pi
