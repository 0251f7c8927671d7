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

/// A lockstep run of `steps` steps without a fault, read back: every stream written once per step
/// (QoS class periodic, periodic_ahead or state) holds at least `steps` messages. Returns
/// "TOPIC: N of STEPS steps; " for each that does not ("" if all do): a writer that had not yet
/// matched the recorder sent its first steps to no one, and no seq gap shows that. Throws
/// imp::Error if the file cannot be read.
std::string StepStreamsShort(const std::string& file, std::uint64_t steps);

}  // namespace imp::tools
