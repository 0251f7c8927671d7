#include "netft_emulator/fault_options.h"

#include <cmath>
#include <cstdlib>

#include "imp/error.h"

namespace imp::tools {
namespace {

double Number(const std::string& option, const std::string& text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) {
    throw Error(option + ": expected a number in " + std::to_string(lo) + ".." +
                std::to_string(hi) + ", got '" + text + "'");
  }
  return v;
}

// "T[:MS]" → {T, MS/1000 or -1}.
TimedFault From(const std::string& option, const std::string& text) {
  const size_t colon = text.find(':');
  TimedFault f;
  f.at_s = Number(option, text.substr(0, colon), 0, 1e6);
  if (colon != std::string::npos) f.for_s = Number(option, text.substr(colon + 1), 0, 1e9) / 1e3;
  return f;
}

}  // namespace

BoxFaults ParseFaults(const FaultTexts& t, std::uint32_t seed) {
  BoxFaults f;
  f.seed = seed;
  if (!t.drop.empty()) f.drop_percent = Number("--drop", t.drop, 0, 100);
  if (!t.duplicate.empty()) f.duplicate_percent = Number("--duplicate", t.duplicate, 0, 100);
  if (!t.reorder.empty()) f.reorder_percent = Number("--reorder", t.reorder, 0, 100);
  if (!t.stall.empty()) {
    const size_t at = t.stall.find('@');
    if (at == std::string::npos) throw Error("--stall: expected MS@T, got '" + t.stall + "'");
    f.stall.for_s = Number("--stall", t.stall.substr(0, at), 0, 1e9) / 1e3;
    f.stall.at_s = Number("--stall", t.stall.substr(at + 1), 0, 1e6);
  }
  if (!t.saturate.empty()) f.saturate = From("--saturate", t.saturate);
  if (!t.error_bit.empty()) {
    const size_t at = t.error_bit.find('@');
    if (at == std::string::npos) {
      throw Error("--error-bit: expected BITS@T[:MS], got '" + t.error_bit + "'");
    }
    const std::string bits = t.error_bit.substr(0, at);
    char* end = nullptr;
    const unsigned long long v = std::strtoull(bits.c_str(), &end, 0);
    if (bits.empty() || *end != '\0' || bits[0] == '-' || v == 0 || v > 0xFFFFFFFFull) {
      throw Error("--error-bit: expected a nonzero 32-bit mask, got '" + bits + "'");
    }
    f.error_bits = static_cast<std::uint32_t>(v);
    f.error = From("--error-bit", t.error_bit.substr(at + 1));
  }
  if (!t.restart.empty()) {
    const TimedFault r = From("--restart", t.restart);
    f.restart_at_s = r.at_s;
    if (r.for_s >= 0) f.restart_down_s = r.for_s;
  }
  return f;
}

}  // namespace imp::tools
