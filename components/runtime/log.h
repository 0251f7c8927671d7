#pragma once
// Process logs: one "NAME: message" line each on stderr (imp_run's per-process log files and
// the tests read that shape), through spdlog off the calling thread: a line is formatted and
// queued (bounded; when full, the oldest line is dropped and counted), and one background
// thread writes and flushes it. The queue is drained when the process exits normally, and the
// number of dropped lines, if any, is the last line.
// IMP_LOG_LEVEL=debug|info|warn|error (default info) sets the least level written.

#include <string>

namespace imp::runtime {

enum class LogLevel { kDebug, kInfo, kWarn, kError };

/// "NAME: message" on stderr, at `level`.
void Log(LogLevel level, const std::string& name, const std::string& message);
/// The same at LogLevel::kInfo.
inline void Log(const std::string& name, const std::string& message) {
  Log(LogLevel::kInfo, name, message);
}

}  // namespace imp::runtime
