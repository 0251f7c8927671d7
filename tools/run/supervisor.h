#pragma once
// The children of one run: started in order, watched while the run lasts (a child that ends
// unasked fails the run), signalled by the fault plan, and stopped in a fixed order with
// SIGTERM, killed if they do not exit in time — also when the run fails. --record's imp_record
// is one of them, but only an observer: once the run has started, its end is reported and the
// run goes on.

#include <chrono>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "run/child_process.h"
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
  const std::string& recorder_failure() const { return recorder_failure_; }

  /// Throws imp::Error with the end of its log if a child has ended, except one that Kill
  /// ended, or if the recorder ended before it was ready. A recorder that ends later is noted
  /// in recorder_failure() and on stderr: the control run goes on without it.
  void Check();
  /// Calls `each_poll`, Check and `done` at 50 Hz until `done` holds. Throws imp::Error
  /// "timed out WHAT" after `timeout_s`, "interrupted" on a stop request, or Check's error.
  void WaitUntil(const std::function<bool()>& done, double timeout_s, const std::string& what);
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
  /// then SIGINT to the recorder if it still runs. Returns a description of every failure
  /// ("" if none); a second call does nothing.
  std::string Stop();

  const std::vector<std::unique_ptr<ChildProcess>>& children() const { return children_; }

 private:
  ChildProcess* Find(const std::string& name);

  std::vector<ChildSpec> specs_;
  std::vector<std::string> stop_order_;
  runtime::StopSignal& stop_;
  std::vector<std::unique_ptr<ChildProcess>> children_;  ///< in start order
  std::unique_ptr<RecorderChild> recorder_;
  std::set<std::string> gone_;
  std::function<void()> each_poll_;
  std::string recorder_failure_;
  bool stopped_ = false;
};

}  // namespace imp::tools
