#include "netft_emulator/fault_options.h"

#include <cmath>
#include <cstdlib>

#include "imp/error.h"

namespace imp::tools {

double ParseFaultNumber(const std::string& option, const std::string& text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi) {
    throw Error(option + ": expected a number in " + std::to_string(lo) + ".." +
                std::to_string(hi) + ", got '" + text + "'");
  }
  return v;
}

TimedFault ParseTimedFault(const std::string& option, const std::string& text) {
  const size_t colon = text.find(':');
  TimedFault f;
  f.at_s = ParseFaultNumber(option, text.substr(0, colon), 0, 1e6);
  if (colon != std::string::npos)
    f.for_s = ParseFaultNumber(option, text.substr(colon + 1), 0, 1e9) / 1e3;
  return f;
}

TimedFault ParseStallFault(const std::string& option, const std::string& text) {
  const size_t at = text.find('@');
  if (at == std::string::npos) throw Error(option + ": expected MS@T, got '" + text + "'");
  TimedFault f;
  f.for_s = ParseFaultNumber(option, text.substr(0, at), 0, 1e9) / 1e3;
  f.at_s = ParseFaultNumber(option, text.substr(at + 1), 0, 1e6);
  return f;
}

BoxFaults ParseFaults(const FaultTexts& t, std::uint32_t seed) {
  BoxFaults f;
  f.seed = seed;
  if (!t.drop.empty()) f.drop_percent = ParseFaultNumber("--drop", t.drop, 0, 100);
  if (!t.duplicate.empty())
    f.duplicate_percent = ParseFaultNumber("--duplicate", t.duplicate, 0, 100);
  if (!t.reorder.empty()) f.reorder_percent = ParseFaultNumber("--reorder", t.reorder, 0, 100);
  if (!t.stall.empty()) f.stall = ParseStallFault("--stall", t.stall);
  if (!t.saturate.empty()) f.saturate = ParseTimedFault("--saturate", t.saturate);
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
    f.error = ParseTimedFault("--error-bit", t.error_bit.substr(at + 1));
  }
  if (!t.restart.empty()) {
    const TimedFault r = ParseTimedFault("--restart", t.restart);
    f.restart_at_s = r.at_s;
    if (r.for_s >= 0) f.restart_down_s = r.for_s;
  }
  return f;
}

}  // namespace imp::tools
