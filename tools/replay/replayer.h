#pragma once
// The replayer behind imp_replay: publishes the messages of an MCAP recording back onto DDS,
// at their original timing (scaled by a rate factor), as fast as possible, or in lockstep with
// a controller (each step's inputs, then wait for the JointCommand answering it).

#include <cstdint>
#include <string>
#include <vector>

#include "imp/contract/qos_profile.h"
#include "imp/transport/transport.h"
#include "runtime/stop_signal.h"

namespace imp::replay {

/// How fast messages are published.
enum class Pace {
  kOriginal,  ///< log-time gaps divided by the rate factor
  kFast,      ///< no waiting at all
  kLockstep,  ///< per header.seq step; waits for the JointCommand answering each JointState
};

/// What to replay and how.
struct ReplayOptions {
  std::string recording;                  ///< MCAP file
  std::vector<std::string> allow, block;  ///< topic patterns ('*' wildcard), as imp_record's
  Pace pace = Pace::kOriginal;
  double rate = 1.0;  ///< kOriginal only; > 0
  bool arm = false;   ///< send ModeCommand kRun to "*" once every writer has matched a reader
  /// Subscribe to imp/joint_command and compare every answer with the recorded JointCommand of
  /// the same answered_seq.
  bool compare = false;
  double match_timeout_s = 30, answer_timeout_s = 10;
};

/// What a replay did.
struct ReplayResult {
  std::uint64_t published = 0;  ///< messages written
  std::uint64_t steps = 0;      ///< lockstep steps answered
  std::uint64_t compared = 0;   ///< answers that had a recorded counterpart
  std::uint64_t identical = 0;  ///< of those, bit-for-bit equal torques
  std::uint64_t missing = 0;    ///< recorded commands never answered by the new controller
  double max_tau_difference_Nm = 0;
};

/// Replays `options.recording` through `participant` with the QoS of `qos`. Throws imp::Error
/// naming the file, topic or step on failure (unreadable file, undecodable payload, no reader
/// matched, a step never answered). Returns early, with what was done, once `stop` is requested.
ReplayResult Replay(const ReplayOptions& options, transport::Participant& participant,
                    const contract::QosProfile& qos, runtime::StopSignal& stop);

}  // namespace imp::replay
