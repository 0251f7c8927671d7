#pragma once
// Running the project's programs from tests: a command's exit status and output, and the JSON
// lines imp_run prints. Header-only, shared by the tests that start real processes.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <limits>
#include <regex>
#include <string>
#include <vector>

namespace imp::test {

/// Exit status (-1 if killed by a signal or not started) and combined stdout + stderr.
struct CommandResult {
  int status = -1;
  std::string out;
};

/// Runs `command` through the shell and waits for it.
inline CommandResult Execute(const std::string& command) {
  CommandResult r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), p) != nullptr) r.out += buf.data();
  const int ws = pclose(p);
  r.status = WIFEXITED(ws) ? WEXITSTATUS(ws) : -1;
  return r;
}

/// The lines of `out` that are JSON objects (one per run for imp_run --json).
inline std::vector<std::string> JsonLines(const std::string& out) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < out.size()) {
    const std::size_t end = out.find('\n', start);
    const std::string line = out.substr(start, end - start);
    if (!line.empty() && line.front() == '{') lines.push_back(line);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return lines;
}

/// The number after "key": in `json` (with `index` 0 or 1: that element of an array); NaN if
/// absent.
inline double JsonNumber(const std::string& json, const std::string& key, int index = -1) {
  const std::string pattern = "\"" + key + "\": ?" + (index < 0 ? "" : "\\[") + "([-+0-9.eE]+)" +
                              (index == 1 ? ", ?([-+0-9.eE]+)" : "");
  std::smatch m;
  if (!std::regex_search(json, m, std::regex(pattern)))
    return std::numeric_limits<double>::quiet_NaN();
  return std::stod(m[index == 1 ? 2 : 1].str());
}

/// The string after "key": in `json`; empty if absent.
inline std::string JsonText(const std::string& json, const std::string& key) {
  std::smatch m;
  return std::regex_search(json, m, std::regex("\"" + key + "\": ?\"([^\"]*)\"")) ? m[1].str() : "";
}

}  // namespace imp::test
