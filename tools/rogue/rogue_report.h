#pragma once
// What imp_rogue reports after its attack: how many bad commands it sent, what joint_io made of
// them (its last Diagnostics) and the largest torque and torque rate the plant received.

#include <array>
#include <cstdint>
#include <string>

#include "imp/contract/messages.h"
#include "imp/json/json.h"

namespace imp::rogue {

/// The outcome of one attack.
struct RogueOutcome {
  std::string kind;                               ///< nan, huge, old, repeat or step
  std::uint64_t sent = 0;                         ///< bad JointCommands written
  msg::Diagnostics joint_io;                      ///< joint_io's last Diagnostics
  std::array<double, 2> tau_max_Nm{0, 0};         ///< largest |τ| the plant applied
  std::array<double, 2> tau_rate_max_Nm_s{0, 0};  ///< largest |Δτ|/Δt between truth samples
  /// Largest fall of the end effector (plant's truth, x_m[1]) below its height when the rogue
  /// started [m], and its largest displacement from there [m].
  double ee_drop_m = 0, ee_shift_m = 0;
};

/// {"kind", "sent", "joint_io_rejected", "joint_io_mode", "joint_io_reason", "tau_max_Nm",
/// "joint_io_rate_limited", "tau_rate_max_Nm_s", "joint_io_conflicting",
/// "joint_io_command_writers", "ee_drop_m", "ee_shift_m"}: the one JSON line imp_rogue prints.
Json RogueReportJson(const RogueOutcome& outcome);

}  // namespace imp::rogue
