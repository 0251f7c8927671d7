#pragma once
// Runs found in MCAP recordings: the ControllerState stream of each recording, split into one
// run per law execution, so that a file holding all three laws (or five runs of one) scores as
// the paper scores (§4.3).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "imp/contract/messages.h"
#include "imp/impedance_law.h"

namespace imp::tools {

/// One Diagnostics sample: a process's cumulative deadline misses at a time of the run.
struct DeadlinePoint {
  double t_s = 0;  ///< Since the run's first JointState [s] (header stamps, one clock).
  std::string component;
  std::uint64_t deadline_missed = 0;
};

/// One run of one law, as recorded.
struct RecordedRun {
  std::string source;                        ///< Recording it came from.
  std::string law;                           ///< ControllerState.law: the registry name of the law.
  std::vector<msg::ControllerState> states;  ///< In recording order.
  /// The recording's "recording" metadata (imp_record: vendor, clock, date_utc, commit, config,
  /// config_sha256, h_s, vendors, profile, ...; "schema_version" 1 when it has none).
  std::map<std::string, std::string> provenance;
  std::map<std::string, double> rates_hz;  ///< Messages per second of each recorded topic.
  std::vector<msg::JointState> joints;     ///< The JointStates recorded during the run.
  /// JointState → JointCommand [µs]: each JointCommand's stamp minus the stamp of the
  /// JointState it answers (wall clock only; in lockstep both are the simulated time).
  std::vector<double> latency_us;
  std::vector<DeadlinePoint> deadlines;  ///< Diagnostics during the run (wall clock only).
};

/// Reads every imp/controller_state message of the MCAP file at `path` and splits the stream into
/// runs: a new run starts where the law changes or the answered sequence number restarts. The
/// JointState, JointCommand and Diagnostics messages go to the run that was last started when
/// they were recorded (the first one before it starts). Throws
/// imp::Error naming the file if it cannot be read, has no ControllerState channel, or a payload
/// does not decode.
std::vector<RecordedRun> ReadRecordedRuns(const std::string& path);

/// Expands the arguments into MCAP files: a directory stands for every *.mcap file in it (sorted).
/// Throws imp::Error for a path that does not exist or a directory without recordings.
std::vector<std::string> ExpandRecordings(const std::vector<std::string>& arguments);

}  // namespace imp::tools
