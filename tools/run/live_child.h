#pragma once
// imp_run --live: imp_live (docs/live.md) as one more child process, started once every process
// is ready (like the recorder, so that its readers never stand in for a process's peers) and
// stopped with SIGINT after the run. It only watches, as an observer: when it fails to start,
// ends during the run (killed, crashed) or does not stop cleanly, that is its failure() (the
// Supervisor reports it) and the control run goes on. Header-only: imp_run is one target.

#include <signal.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "run/child_process.h"

namespace imp::tools {

class LiveChild {
 public:
  /// Starts `imp_live` with the system's `common` options and `own` (--bind, --port) and waits
  /// up to 10 s for its participant to exist (nothing else starts meanwhile, see RecorderChild);
  /// a failure is noted in failure().
  LiveChild(const std::string& exe, std::vector<std::string> common,
            const std::vector<std::string>& own, const std::string& log_path) {
    std::vector<std::string> argv = {exe};
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(), own.begin(), own.end());
    try {
      child_ = std::make_unique<ChildProcess>("live", argv, log_path);
    } catch (const std::exception& e) {
      failure_ = std::string("live view could not start: ") + e.what();
      return;
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (child_->LogTail(50).find("imp_live: serving") == std::string::npos) {
      if (auto how = child_->Poll()) {
        failure_ = "live view ended at start (" + *how + "); see " + log_path;
        std::fprintf(stderr, "imp_run: last lines of %s:\n%s", log_path.c_str(),
                     child_->LogTail(8).c_str());
        return;
      }
      if (std::chrono::steady_clock::now() > until) {
        failure_ = "live view did not start within 10 s; see " + log_path;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));  // re-check its log at 100 Hz
    }
    const std::string tail = child_->LogTail(50);  // clients may have connected already
    const std::size_t from = tail.find("serving");
    std::fprintf(stderr, "imp_run: live view: %s\n",
                 tail.substr(from, tail.find('\n', from) - from).c_str());
  }

  /// A live view still running (imp_run failed) is stopped too.
  ~LiveChild() { Stop(); }
  LiveChild(const LiveChild&) = delete;
  LiveChild& operator=(const LiveChild&) = delete;

  /// How it failed ("" while it serves): one line with its log's path.
  const std::string& failure() const { return failure_; }

  /// Notes an end during the run (non-blocking); true if it has failed by now.
  bool Check() {
    if (failure_.empty() && child_) {
      if (auto how = child_->Poll())
        failure_ = "live view ended during the run (" + *how + "); see " + child_->log_path();
    }
    return !failure_.empty();
  }

  /// SIGINT, up to 10 s for its exit 0 (else its failure); a second call does nothing.
  void Stop() {
    if (Check() || !child_ || !child_->running()) return;
    const auto status = child_->Stop(SIGINT, std::chrono::seconds(10));
    if (!status) {
      child_->Stop(SIGKILL, std::chrono::seconds(5));
      failure_ = "live view did not stop within 10 s of SIGINT; see " + child_->log_path();
    } else if (*status != 0) {
      failure_ = "live view exited with status " + std::to_string(*status) + " on SIGINT; see " +
                 child_->log_path();
    }
  }

 private:
  std::unique_ptr<ChildProcess> child_;
  std::string failure_;
};

}  // namespace imp::tools
