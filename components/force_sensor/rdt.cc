#include "force_sensor/rdt.h"

#include <cmath>
#include <limits>

namespace imp::rdt {
namespace {

void Put16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 8);
  p[1] = static_cast<std::uint8_t>(v);
}

void Put32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}

std::uint16_t Get16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>((static_cast<unsigned>(p[0]) << 8) | p[1]);
}

std::uint32_t Get32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | p[i];
  return v;
}

std::int32_t CountOf(double units) {
  constexpr double lo = std::numeric_limits<std::int32_t>::min();
  constexpr double hi = std::numeric_limits<std::int32_t>::max();
  if (std::isnan(units)) return 0;
  const double r = std::round(units);
  if (r <= lo) return std::numeric_limits<std::int32_t>::min();
  if (r >= hi) return std::numeric_limits<std::int32_t>::max();
  return static_cast<std::int32_t>(r);
}

}  // namespace

bool IsKnownCommand(std::uint16_t value) {
  switch (static_cast<Command>(value)) {
    case Command::kStop:
    case Command::kStartRealTime:
    case Command::kStartBuffered:
    case Command::kSetSoftwareBias:
      return true;
  }
  return false;
}

std::array<std::uint8_t, kRequestBytes> EncodeRequest(const Request& r) {
  std::array<std::uint8_t, kRequestBytes> b{};
  Put16(&b[0], kRequestHeader);
  Put16(&b[2], static_cast<std::uint16_t>(r.command));
  Put32(&b[4], r.sample_count);
  return b;
}

std::optional<Request> DecodeRequest(const std::uint8_t* data, std::size_t size) {
  if (size != kRequestBytes || Get16(data) != kRequestHeader || !IsKnownCommand(Get16(data + 2))) {
    return std::nullopt;
  }
  return Request{static_cast<Command>(Get16(data + 2)), Get32(data + 4)};
}

std::array<std::uint8_t, kRecordBytes> EncodeRecord(const Record& r) {
  std::array<std::uint8_t, kRecordBytes> b{};
  Put32(&b[0], r.rdt_sequence);
  Put32(&b[4], r.ft_sequence);
  Put32(&b[8], r.status);
  for (int i = 0; i < 6; ++i) Put32(&b[12 + 4 * i], static_cast<std::uint32_t>(r.counts[i]));
  return b;
}

std::optional<Record> DecodeRecord(const std::uint8_t* data, std::size_t size) {
  if (size != kRecordBytes) return std::nullopt;
  Record r;
  r.rdt_sequence = Get32(data);
  r.ft_sequence = Get32(data + 4);
  r.status = Get32(data + 8);
  for (int i = 0; i < 6; ++i) r.counts[i] = static_cast<std::int32_t>(Get32(data + 12 + 4 * i));
  return r;
}

Vec6 ToWrench(const std::array<std::int32_t, 6>& counts, const Calibration& c) {
  Vec6 w;
  for (int i = 0; i < 6; ++i) {
    w(i) = static_cast<double>(counts[i]) / (i < 3 ? c.counts_per_force : c.counts_per_torque);
  }
  return w;
}

std::array<std::int32_t, 6> ToCounts(const Vec6& wrench, const Calibration& c) {
  std::array<std::int32_t, 6> counts{};
  for (int i = 0; i < 6; ++i) {
    counts[i] = CountOf(wrench(i) * (i < 3 ? c.counts_per_force : c.counts_per_torque));
  }
  return counts;
}

}  // namespace imp::rdt
