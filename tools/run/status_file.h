#pragma once
// imp_run --status-file PATH: the state of a running system as one JSON object, replaced
// atomically (write + rename) at most twice a second, read by `deploy/imp_deploy status`:
//   {"phase":"starting|running|stopping|done|failed","law":"pd","imp_run_pid":N,
//    "processes":{"plant":{"pid":N,"alive":true,"exit_status":-1,"log":"…","mode":"running",
//                          "deadline_missed":0,"liveliness_lost":0},...}}

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "imp/contract/messages.h"
#include "run/child_process.h"

namespace imp::tools {

class StatusFile {
 public:
  /// `path` "": Update does nothing.
  explicit StatusFile(std::string path) : path_(std::move(path)) {}

  /// Writes the file unless it was written less than 0.5 s ago (`force`: always).
  void Update(const std::string& phase, const std::string& law,
              const std::vector<std::unique_ptr<ChildProcess>>& children,
              const std::map<std::string, msg::Diagnostics>& diagnostics, bool force);

 private:
  std::string path_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace imp::tools
