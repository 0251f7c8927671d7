#pragma once
// imp_netft_emulator's fault options as text → BoxFaults; throws imp::Error naming the option.

#include <string>

#include "netft_emulator/netft_box.h"

namespace imp::tools {

struct FaultTexts {
  std::string drop, duplicate, reorder;  ///< "P" [%]
  std::string stall;                     ///< "MS@T": frozen for MS ms from T s
  std::string saturate, error_bit;       ///< "T[:MS]"; error_bit "BITS@T[:MS]"
  std::string restart;                   ///< "T[:MS]": reboot at T taking MS (default 100)
};

BoxFaults ParseFaults(const FaultTexts& t, std::uint32_t seed);

/// `text` as a number in [lo, hi]; throws imp::Error naming `option` (also
/// imp_udp_image_emulator's).
double ParseFaultNumber(const std::string& option, const std::string& text, double lo, double hi);
/// "T[:MS]" → {T s, MS/1000 s or -1: until the end}.
TimedFault ParseTimedFault(const std::string& option, const std::string& text);
/// "MS@T" → {T s, MS/1000 s}.
TimedFault ParseStallFault(const std::string& option, const std::string& text);

}  // namespace imp::tools
