#pragma once
// imp_run --live: imp_live (docs/live.md) as one more child process, started once every process
// is ready (like the recorder, so that its readers never stand in for a process's peers) and
// stopped with SIGINT after the run. It only watches: when it fails to start or ends early, imp_run
// says so on stderr and the control run goes on. Header-only: imp_run is one target.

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
  /// a failure is only reported.
  LiveChild(const std::string& exe, std::vector<std::string> common,
            const std::vector<std::string>& own, const std::string& log_path) {
    std::vector<std::string> argv = {exe};
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(), own.begin(), own.end());
    try {
      child_ = std::make_unique<ChildProcess>("live", argv, log_path);
    } catch (const std::exception& e) {
      Warn(std::string("cannot start imp_live: ") + e.what());
      return;
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (child_->LogTail(50).find("imp_live: serving") == std::string::npos) {
      if (auto how = child_->Poll()) {
        Warn("imp_live ended at start (" + *how + "); last lines of " + log_path + ":\n" +
             child_->LogTail(8));
        return;
      }
      if (std::chrono::steady_clock::now() > until) {
        Warn("imp_live did not start within 10 s (see " + log_path + ")");
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));  // re-check its log at 100 Hz
    }
    const std::string tail = child_->LogTail(50);  // clients may have connected already
    const std::size_t from = tail.find("serving");
    std::fprintf(stderr, "imp_run: live view: %s\n",
                 tail.substr(from, tail.find('\n', from) - from).c_str());
  }

  /// SIGINT, up to 10 s for its exit; a failure is only reported.
  ~LiveChild() {
    if (!child_) return;
    if (auto how = child_->Poll()) {
      Warn("imp_live ended during the run (" + *how + "); see " + child_->log_path());
      return;
    }
    const auto status = child_->Stop(SIGINT, std::chrono::seconds(10));
    if (!status || *status != 0) Warn("imp_live did not stop cleanly; see " + child_->log_path());
  }
  LiveChild(const LiveChild&) = delete;
  LiveChild& operator=(const LiveChild&) = delete;

 private:
  static void Warn(const std::string& what) {
    std::fprintf(stderr, "imp_run: %s\nimp_run: the control run goes on without the live view\n",
                 what.c_str());
  }

  std::unique_ptr<ChildProcess> child_;
};

}  // namespace imp::tools
