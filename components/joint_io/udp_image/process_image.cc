#include "joint_io/udp_image/process_image.h"

#include <cmath>

namespace imp::pi {
namespace {

void Put16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
void Put32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void Put64(std::uint8_t* p, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint16_t Get16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
std::uint32_t Get32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
std::uint64_t Get64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

// Bytes 0..3 (magic, version, type) and the trailing CRC of a frame of `size` bytes.
DecodeError CheckFrame(const std::uint8_t* d, std::size_t got, std::size_t size,
                       std::uint8_t type) {
  if (got != size) return DecodeError::kSize;
  if (Get16(d) != kMagic) return DecodeError::kMagic;
  if (d[2] != kVersion) return DecodeError::kVersion;
  if (d[3] != type) return DecodeError::kType;
  if (Get32(d + size - 4) != Crc32(d, size - 4)) return DecodeError::kCrc;
  return DecodeError::kNone;
}

void Header(std::uint8_t* d, std::uint8_t type) {
  Put16(d, kMagic);
  d[2] = kVersion;
  d[3] = type;
}

}  // namespace

const char* DecodeErrorName(DecodeError e) {
  switch (e) {
    case DecodeError::kNone:
      return "none";
    case DecodeError::kSize:
      return "wrong size";
    case DecodeError::kMagic:
      return "bad magic";
    case DecodeError::kVersion:
      return "unknown version";
    case DecodeError::kType:
      return "wrong frame type";
    case DecodeError::kCrc:
      return "CRC mismatch";
    case DecodeError::kReserved:
      return "reserved bytes not zero";
  }
  return "?";
}

std::uint32_t Crc32(const std::uint8_t* data, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int b = 0; b < 8; ++b) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

std::int32_t TorqueToSetpoint(double tau_Nm) {
  const double v = std::round(tau_Nm / kTorqueUnitNm);
  if (!(v > -2147483648.0)) return INT32_MIN;  // NaN too: never sent (joint_io holds finite)
  if (v > 2147483647.0) return INT32_MAX;
  return static_cast<std::int32_t>(v);
}

std::array<std::uint8_t, kInputSize> Encode(const InputFrame& f) {
  std::array<std::uint8_t, kInputSize> d{};
  Header(d.data(), kInputType);
  Put32(&d[4], f.seq);
  Put32(&d[8], f.echo);
  Put64(&d[12], f.time_ns);
  Put32(&d[20], static_cast<std::uint32_t>(f.position_counts[0]));
  Put32(&d[24], static_cast<std::uint32_t>(f.position_counts[1]));
  Put32(&d[28], static_cast<std::uint32_t>(f.velocity_counts_s[0]));
  Put32(&d[32], static_cast<std::uint32_t>(f.velocity_counts_s[1]));
  Put16(&d[36], f.status);
  // 38..39 reserved, zero
  Put32(&d[40], Crc32(d.data(), 40));
  return d;
}

std::array<std::uint8_t, kOutputSize> Encode(const OutputFrame& f) {
  std::array<std::uint8_t, kOutputSize> d{};
  Header(d.data(), kOutputType);
  Put32(&d[4], f.seq);
  Put32(&d[8], f.echo);
  Put32(&d[12], static_cast<std::uint32_t>(f.torque_uNm[0]));
  Put32(&d[16], static_cast<std::uint32_t>(f.torque_uNm[1]));
  Put16(&d[20], f.control);
  // 22..23 reserved, zero
  Put32(&d[24], Crc32(d.data(), 24));
  return d;
}

std::optional<InputFrame> DecodeInput(const std::uint8_t* d, std::size_t size, DecodeError* error) {
  DecodeError e = CheckFrame(d, size, kInputSize, kInputType);
  if (e == DecodeError::kNone && Get16(d + 38) != 0) e = DecodeError::kReserved;
  if (error != nullptr) *error = e;
  if (e != DecodeError::kNone) return std::nullopt;
  InputFrame f;
  f.seq = Get32(d + 4);
  f.echo = Get32(d + 8);
  f.time_ns = Get64(d + 12);
  f.position_counts = {static_cast<std::int32_t>(Get32(d + 20)),
                       static_cast<std::int32_t>(Get32(d + 24))};
  f.velocity_counts_s = {static_cast<std::int32_t>(Get32(d + 28)),
                         static_cast<std::int32_t>(Get32(d + 32))};
  f.status = Get16(d + 36);
  return f;
}

std::optional<OutputFrame> DecodeOutput(const std::uint8_t* d, std::size_t size,
                                        DecodeError* error) {
  DecodeError e = CheckFrame(d, size, kOutputSize, kOutputType);
  if (e == DecodeError::kNone && Get16(d + 22) != 0) e = DecodeError::kReserved;
  if (error != nullptr) *error = e;
  if (e != DecodeError::kNone) return std::nullopt;
  OutputFrame f;
  f.seq = Get32(d + 4);
  f.echo = Get32(d + 8);
  f.torque_uNm = {static_cast<std::int32_t>(Get32(d + 12)),
                  static_cast<std::int32_t>(Get32(d + 16))};
  f.control = Get16(d + 20);
  return f;
}

}  // namespace imp::pi
