#pragma once
// A child process started with fork/exec, its stdout and stderr going to a log file. It is
// tied to its parent: in a process group of its own (a terminal's Ctrl-C reaches only the
// parent, which stops its children in order) and with SIGTERM as its parent-death signal, so
// that it stops as on the stop sequence's SIGTERM when the parent dies, even by SIGKILL.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace imp::tools {

class ChildProcess {
 public:
  /// Starts `argv[0]` with `argv`; throws imp::Error if it cannot be started.
  ChildProcess(std::string name, const std::vector<std::string>& argv, const std::string& log_path);
  /// A child still running is asked to stop (SIGTERM) and reaped; only one that has not
  /// stopped after kStopTimeout is killed (SIGKILL), and that is said on stderr.
  ~ChildProcess();
  static constexpr std::chrono::seconds kStopTimeout{30};
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Non-blocking: the exit description if the child has ended ("exit 0", "signal 9").
  std::optional<std::string> Poll();
  /// Sends `signal`; then waits up to `timeout` for the exit. Returns the exit status (128 +
  /// signal number if killed by one), or nullopt on timeout.
  std::optional<int> Stop(int signal, std::chrono::milliseconds timeout);
  /// CPU time [s] (user + system) and peak resident memory [MiB] so far, from /proc; zeros if
  /// the child has ended.
  struct Usage {
    double cpu_s = 0, peak_rss_mib = 0;
  };
  Usage ResourceUsage() const;
  /// Sends `signal` without waiting (e.g. SIGSTOP/SIGCONT for fault injection).
  void Signal(int signal);
  int exit_status() const { return status_; }
  pid_t pid() const { return pid_; }
  bool running() const { return running_; }
  const std::string& name() const { return name_; }
  const std::string& log_path() const { return log_path_; }
  /// Before a stuck child is killed: its threads' stacks, appended to its log by gdb if gdb is
  /// on PATH (bounded to 20 s), so that a hang leaves the place it hung. True if written.
  bool DumpStacks() const;
  /// Last `lines` lines of the log, for error reports.
  std::string LogTail(int lines) const;

 private:
  void Record(int wait_status);

  std::string name_, log_path_;
  pid_t pid_ = -1;
  bool running_ = false;
  int status_ = -1;
};

}  // namespace imp::tools
