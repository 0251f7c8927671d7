#pragma once
// imp_run --record FILE: imp_record as one more child process. It is started right after the
// system's processes (which wait for its readers: --observers), is ready once its readers have
// matched every writer of the system (it creates a ready file), and is stopped with SIGINT after
// them, so the recording holds the whole run. Header-only: imp_run is one target.

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "imp/error.h"
#include "run/child_process.h"

namespace imp::tools {

class RecorderChild {
 public:
  /// Starts `imp_record` with the system's `common` options (config, qos, clock, vendor, domain,
  /// network) writing `output`; its log goes to `log_path`. Throws imp::Error.
  RecorderChild(const std::string& exe, std::vector<std::string> common, const std::string& output,
                const std::string& compression, const std::string& log_path)
      : ready_file_(log_path + ".ready") {
    ::unlink(ready_file_.c_str());
    std::vector<std::string> argv = {exe};
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(),
                {"--output", output, "--compression", compression, "--ready-file", ready_file_});
    child_ = std::make_unique<ChildProcess>("recorder", argv, log_path);
    // Returns once its DDS participant exists (its failures to start then show here, before
    // imp_run waits for the processes).
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (child_->LogTail(50).find("imp_record: recording") == std::string::npos) {
      Check();
      if (std::chrono::steady_clock::now() > until) {
        throw Error("recorder did not start within 30 s; last lines of " + log_path + ":\n" +
                    child_->LogTail(8));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));  // re-check its log at 100 Hz
    }
  }

  /// A recorder still running (imp_run failed) is asked to finalise its file too.
  ~RecorderChild() {
    if (child_ && child_->running()) child_->Stop(SIGINT, std::chrono::seconds(10));
  }
  RecorderChild(const RecorderChild&) = delete;
  RecorderChild& operator=(const RecorderChild&) = delete;

  /// Whether the recorder has matched every writer of the system.
  bool Ready() const {
    struct stat st;
    return ::stat(ready_file_.c_str(), &st) == 0;
  }

  /// Throws imp::Error (with the end of its log) if the recorder has ended.
  void Check() {
    if (auto how = child_->Poll()) {
      throw Error("recorder ended early (" + *how + "); last lines of " + child_->log_path() +
                  ":\n" + child_->LogTail(8));
    }
  }

  /// SIGINT, then waits for the finalised file; returns a failure description or "".
  std::string Stop() {
    const auto status = child_->Stop(SIGINT, std::chrono::seconds(30));
    if (!status) {
      child_->Stop(SIGKILL, std::chrono::seconds(5));
      return "recorder did not stop within 30 s of SIGINT\n";
    }
    if (*status != 0) {
      return "recorder exited with status " + std::to_string(*status) + ":\n" + child_->LogTail(8);
    }
    std::string last = child_->LogTail(1);  // "imp_record: total ... lost N ...; wrote FILE"
    last.erase(0, last.find_first_not_of(" \t\n"));
    while (!last.empty() && (last.back() == '\n' || last.back() == ' ')) last.pop_back();
    std::fprintf(stderr, "imp_run: recorder: %s\n", last.c_str());
    return "";
  }

 private:
  std::string ready_file_;
  std::unique_ptr<ChildProcess> child_;
};

}  // namespace imp::tools
