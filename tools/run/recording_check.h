#pragma once
// --record with a fault: is the recording complete up to the fault? No sample of a counted
// stream missing before it, and every ControllerState imp_run received from before it also in
// the file.

#include <cstdint>
#include <string>
#include <vector>

#include "imp/contract/messages.h"
#include "run/run_json.h"

namespace imp::tools {

/// Reads `file` back up to the fault (CLOCK_REALTIME `fault_log_ns`, plant time `fault_t_s`)
/// and compares it with the `states` imp_run received; names each gap on stderr. Throws
/// imp::Error if the file cannot be read.
RecordingBeforeFault CheckRecordingBeforeFault(const std::string& file, std::uint64_t fault_log_ns,
                                               double fault_t_s,
                                               const std::vector<msg::ControllerState>& states);

}  // namespace imp::tools
