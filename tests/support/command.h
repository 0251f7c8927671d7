#pragma once
// Running the project's programs from tests: a command's exit status and output, and the JSON
// lines imp_run prints (read with nlohmann-json). Header-only, shared by the tests that start
// real processes.

#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "imp/json/json.h"

namespace imp::test {

/// The whole text of the file at `path` ("" if it cannot be read).
inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Polls `done` every 10 ms for at most `timeout` (a bounded wait on a condition, not a sleep
/// standing in for one); true once it holds.
inline bool WaitUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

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

/// `json` parsed; a discarded value (is_discarded()) if it is not valid JSON.
inline Json ParseJson(const std::string& json) { return Json::parse(json, nullptr, false); }

/// The number under `key` of the JSON object `json` (with `index` >= 0: that element of the
/// array there); NaN if `json` is not a JSON object or holds no such number.
inline double JsonNumber(const std::string& json, const std::string& key, int index = -1) {
  const Json j = ParseJson(json);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!j.is_object() || !j.contains(key)) return nan;
  const Json& v = j[key];
  if (index < 0) return v.is_number() ? v.get<double>() : nan;
  const auto i = static_cast<std::size_t>(index);
  return v.is_array() && i < v.size() && v[i].is_number() ? v[i].get<double>() : nan;
}

/// The string under `key` of the JSON object `json`; empty if absent or not a string.
inline std::string JsonText(const std::string& json, const std::string& key) {
  const Json j = ParseJson(json);
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}

}  // namespace imp::test
