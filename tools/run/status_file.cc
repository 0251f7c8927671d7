#include "run/status_file.h"

#include <unistd.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "imp/contract/topics.h"

namespace imp::tools {

void StatusFile::Update(const std::string& phase, const std::string& law,
                        const std::vector<std::unique_ptr<ChildProcess>>& children,
                        const std::map<std::string, msg::Diagnostics>& diagnostics, bool force) {
  if (path_.empty()) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_ < std::chrono::milliseconds(500)) return;
  last_ = now;
  nlohmann::ordered_json processes = nlohmann::ordered_json::object();
  for (const auto& c : children) {
    nlohmann::ordered_json p = {{"pid", c->pid()},
                                {"alive", c->running()},
                                {"exit_status", c->exit_status()},
                                {"log", c->log_path()}};
    const auto d = diagnostics.find(c->name());
    if (d != diagnostics.end()) {
      p["mode"] = msg::EnumName(d->second.mode);
      p["deadline_missed"] = d->second.deadline_missed;
      p["liveliness_lost"] = d->second.liveliness_lost;
    }
    processes[c->name()] = std::move(p);
  }
  const nlohmann::ordered_json status = {{"phase", phase},
                                         {"law", law},
                                         {"imp_run_pid", getpid()},
                                         {"processes", std::move(processes)}};
  const std::string tmp = path_ + ".tmp";
  if (FILE* f = std::fopen(tmp.c_str(), "w")) {
    std::fputs(
        (status.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n").c_str(), f);
    std::fclose(f);
    std::rename(tmp.c_str(), path_.c_str());
  }
}

}  // namespace imp::tools
