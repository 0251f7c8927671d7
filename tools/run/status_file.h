#pragma once
// imp_run --status-file PATH: the state of a running system as one JSON object, replaced
// atomically (write + rename) at most twice a second, read by `deploy/imp_deploy status`:
//   {"phase":"starting|running|stopping|done|failed","law":"pd","imp_run_pid":N,
//    "processes":{"plant":{"pid":N,"alive":true,"mode":"running","deadline_missed":0,...},...}}
// Header-only: imp_run is one target.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "imp/contract/topics.h"
#include "imp/transport/transport.h"
#include "run/child_process.h"

namespace imp::tools {

class StatusFile {
 public:
  explicit StatusFile(std::string path) : path_(std::move(path)) {}

  /// Writes the file unless it was written less than 0.5 s ago (`force`: always).
  void Update(const std::string& phase, const std::string& law,
              const std::vector<std::unique_ptr<ChildProcess>>& children,
              const std::map<std::string, msg::Diagnostics>& diagnostics, bool force) {
    if (path_.empty()) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    std::string json = "{\"phase\":\"" + phase + "\",\"law\":\"" + law +
                       "\",\"imp_run_pid\":" + std::to_string(getpid()) + ",\"processes\":{";
    bool first = true;
    for (const auto& c : children) {
      json += (first ? "\"" : ",\"") + c->name() + "\":{\"pid\":" + std::to_string(c->pid()) +
              ",\"alive\":" + (c->running() ? "true" : "false") +
              ",\"exit_status\":" + std::to_string(c->exit_status()) + ",\"log\":\"" +
              c->log_path() + "\"";
      first = false;
      const auto d = diagnostics.find(c->name());
      if (d != diagnostics.end()) {
        json += std::string(",\"mode\":\"") +
                contract::ModeName(static_cast<contract::Mode>(d->second.mode)) +
                "\",\"deadline_missed\":" + std::to_string(d->second.deadline_missed) +
                ",\"liveliness_lost\":" + std::to_string(d->second.liveliness_lost);
      }
      json += "}";
    }
    json += "}}\n";
    const std::string tmp = path_ + ".tmp";
    if (FILE* f = std::fopen(tmp.c_str(), "w")) {
      std::fputs(json.c_str(), f);
      std::fclose(f);
      std::rename(tmp.c_str(), path_.c_str());
    }
  }

 private:
  std::string path_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace imp::tools
