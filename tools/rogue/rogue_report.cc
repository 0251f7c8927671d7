#include "rogue/rogue_report.h"

namespace imp::rogue {

Json RogueReportJson(const RogueOutcome& o) {
  Json j;
  j["kind"] = o.kind;
  j["sent"] = o.sent;
  j["joint_io_rejected"] = o.joint_io.samples_rejected;
  j["joint_io_mode"] = o.joint_io.mode;
  j["joint_io_reason"] = o.joint_io.reason;
  j["tau_max_Nm"] = o.tau_max_Nm;
  j["joint_io_rate_limited"] = o.joint_io.torque_rate_limited;
  j["tau_rate_max_Nm_s"] = o.tau_rate_max_Nm_s;
  j["joint_io_conflicting"] = o.joint_io.conflicting_answers;
  j["joint_io_command_writers"] = o.joint_io.command_writers;
  j["ee_drop_m"] = o.ee_drop_m;
  j["ee_shift_m"] = o.ee_shift_m;
  return j;
}

}  // namespace imp::rogue
