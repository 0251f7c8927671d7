#pragma once
// The fault experiment of one run as a list of timed actions (--pause, --kill, --restart,
// --rearm, --at), parsed and checked before anything starts. FaultRunner carries them out.

#include <string>
#include <vector>

#include "run/run_options.h"

namespace imp::tools {

/// One action, `at_s` seconds of wall time after the run command.
struct FaultAction {
  enum class Kind {
    kPause,     ///< SIGSTOP `process`; the fault's instant
    kContinue,  ///< SIGCONT `process`
    kShell,     ///< /bin/sh -c `command`; the first one's start is the fault's instant
    kRestart,   ///< start the killed `process` again
    kRearm,     ///< ModeCommand run again, once a restarted process is ready
    kKill,      ///< SIGKILL `process`; the fault's instant
  };
  Kind kind;
  double at_s = 0;
  std::string process;  ///< kPause, kContinue, kRestart, kKill
  std::string command;  ///< kShell
  int after = -1;       ///< index of the action that must have been carried out first; -1 none
};

/// The actions in the order they are tried at each poll (a due action whose `after` is done
/// is carried out), and what they mean for the run as a whole.
struct FaultPlan {
  std::vector<FaultAction> actions;
  /// The --kill process ("": none); the run then lasts duration_s (lockstep: and the lease
  /// after the kill, run_main.cc).
  std::string killed;
  std::string restarted;  ///< the --restart process ("": none); the re-arm waits for it
};

/// Turns the options into a plan; throws imp::Error naming the option (e.g. "--kill: unknown
/// process 'x'", "--restart: must come after the --kill time").
FaultPlan ParseFaultPlan(const FaultOptions& o);

}  // namespace imp::tools
