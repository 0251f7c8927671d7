#pragma once
// The children of one run: started in order, watched while the run lasts (a child that ends
// unasked fails the run), signalled by the fault plan, and stopped in a fixed order with
// SIGTERM, killed if they do not exit in time — also when the run fails. The observers —
// --record's imp_record, --live's imp_live and processes imp_run did not start but watches
// (--observe, e.g. imp_deploy's imp_bridge) — are watched too, but their failure (to start,
// or an end during the run) is only noted (observer_failures) and the run goes on.

#include <chrono>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "run/child_process.h"
#include "run/live_child.h"
#include "run/recorder_child.h"
#include "runtime/stop_signal.h"

namespace imp::tools {

/// How to start one child.
struct ChildSpec {
  std::string name;
  std::vector<std::string> argv;
  std::string log_path;
};

class Supervisor {
 public:
  /// Starts every child of `start_order`; `stop_order` names them in the order Stop ends them.
  /// `stop` (SIGINT/SIGTERM of imp_run) interrupts every wait. Throws imp::Error.
  Supervisor(std::vector<ChildSpec> start_order, std::vector<std::string> stop_order,
             runtime::StopSignal& stop);
  /// Children still running (the run failed) are stopped as Stop does, in stop order.
  ~Supervisor();
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  /// Starts imp_record (RecorderChild) beside the others; Check and Stop include it.
  void StartRecorder(const std::string& exe, const std::vector<std::string>& common,
                     const std::string& output, const std::string& compression,
                     const std::string& log_path);
  bool RecorderReady() const { return recorder_ && recorder_->Ready(); }
  /// How the recorder ended once it was ready (killed, disk full, ...); "" while it records.
  std::string recorder_failure() const { return ObserverFailure("recorder"); }
  /// Starts imp_live (LiveChild) with `common` and its `own` options; a failure to start is
  /// noted as the observer "live" fails.
  void StartLive(const std::string& exe, const std::vector<std::string>& common,
                 const std::vector<std::string>& own, const std::string& log_path);
  /// Watches process `pid`, which this imp_run did not start, as the observer `name`
  /// (imp_deploy's imp_bridge: --observe bridge=PID); its end is noted as an observer's. With
  /// `run_needs_it` (the bridge in lockstep) stderr says the run stops instead of going on.
  void WatchExternal(const std::string& name, pid_t pid, bool run_needs_it = false);
  /// The observers that failed, in the order they did: (name, one line saying how, with its
  /// log's path). Reported on stderr when noted.
  const std::vector<std::pair<std::string, std::string>>& observer_failures() const {
    return observer_failures_;
  }
  /// The failure noted for observer `name`; "" if none.
  std::string ObserverFailure(const std::string& name) const;

  /// Throws imp::Error with the end of its log if a child has ended, except one that Kill
  /// ended, or if the recorder ended before it was ready. An observer that ends later is noted
  /// in observer_failures() and on stderr: the control run goes on without it.
  void Check();
  /// Calls `each_poll`, Check and `done` at 50 Hz until `done` holds. Throws imp::Error
  /// "timed out WHAT" (followed by `why()` if given) after `timeout_s`, "interrupted" on a stop
  /// request, or Check's error.
  void WaitUntil(const std::function<bool()>& done, double timeout_s, const std::string& what,
                 const std::function<std::string()>& why = nullptr);
  /// Called at every poll of WaitUntil (e.g. to keep a status file).
  void OnPoll(std::function<void()> each_poll) { each_poll_ = std::move(each_poll); }

  void Signal(const std::string& name, int signal);  ///< e.g. SIGSTOP / SIGCONT
  /// SIGKILL: from now on the child's end is expected, until Restart.
  void Kill(const std::string& name);
  /// Starts a killed child again with its command line, its log in `log_path`.
  void Restart(const std::string& name, const std::string& log_path);
  /// Killed and not restarted.
  bool Gone(const std::string& name) const { return gone_.count(name) != 0; }
  /// The names of the children not Gone, in start order.
  std::vector<std::string> Running() const;

  /// SIGTERM to each child in stop order, 30 s each to exit 0 (then SIGKILL, said on stderr),
  /// then SIGINT to the recorder and the live view if they still run. Returns a description of
  /// every failure of a process or of the recorder's stop ("" if none; the live view's is
  /// noted as its observer failure); a second call does nothing.
  std::string Stop();

  const std::vector<std::unique_ptr<ChildProcess>>& children() const { return children_; }

 private:
  ChildProcess* Find(const std::string& name);
  void NoteObserverFailure(const std::string& name, const std::string& what);

  /// A process watched by pid (not a child): its /proc start time tells a reused pid apart.
  struct External {
    std::string name;
    pid_t pid = 0;
    std::string start_time;
  };

  std::vector<ChildSpec> specs_;
  std::vector<std::string> stop_order_;
  runtime::StopSignal& stop_;
  std::vector<std::unique_ptr<ChildProcess>> children_;  ///< in start order
  std::unique_ptr<RecorderChild> recorder_;
  std::unique_ptr<LiveChild> live_;
  std::vector<External> external_;
  std::set<std::string> gone_;
  std::set<std::string> needed_;  ///< observers the run cannot go on without (WatchExternal)
  std::function<void()> each_poll_;
  std::vector<std::pair<std::string, std::string>> observer_failures_;
  bool stopped_ = false;
};

}  // namespace imp::tools
