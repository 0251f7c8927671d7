#pragma once
// Runs found in MCAP recordings: the ControllerState stream of each recording, split into one
// run per law execution, so that a file holding all three laws (or five runs of one) scores as
// the paper scores (§4.3).

#include <string>
#include <vector>

#include "imp/contract/messages.h"
#include "imp/impedance_law.h"

namespace imp::tools {

/// One run of one law, as recorded.
struct RecordedRun {
  std::string source;                        ///< Recording it came from.
  std::string law;                           ///< ControllerState.law: the registry name of the law.
  std::vector<msg::ControllerState> states;  ///< In recording order.
};

/// Reads every imp/controller_state message of the MCAP file at `path` and splits the stream into
/// runs: a new run starts where the law changes or the answered sequence number restarts. Throws
/// imp::Error naming the file if it cannot be read, has no ControllerState channel, or a payload
/// does not decode.
std::vector<RecordedRun> ReadRecordedRuns(const std::string& path);

/// Expands the arguments into MCAP files: a directory stands for every *.mcap file in it (sorted).
/// Throws imp::Error for a path that does not exist or a directory without recordings.
std::vector<std::string> ExpandRecordings(const std::vector<std::string>& arguments);

}  // namespace imp::tools
