#include "runtime/log.h"

#include <pthread.h>
#include <signal.h>
#include <spdlog/async_logger.h>
#include <spdlog/details/thread_pool.h>
#include <spdlog/sinks/stdout_sinks.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>

namespace imp::runtime {
namespace {

constexpr std::size_t kQueueLines = 8192;  // ~1 MiB of queued lines at most

spdlog::level::level_enum LevelOf(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug:
      return spdlog::level::debug;
    case LogLevel::kInfo:
      return spdlog::level::info;
    case LogLevel::kWarn:
      return spdlog::level::warn;
    case LogLevel::kError:
      return spdlog::level::err;
  }
  return spdlog::level::info;
}

// The one async logger of the process, created on first use and drained at exit.
class Backend {
 public:
  Backend() {
    // The writer thread must never take SIGINT/SIGTERM, which StopSignal waits for: it is
    // created with every signal blocked (threads inherit the creator's mask).
    sigset_t all, previous;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, &previous);
    pool_ = std::make_shared<spdlog::details::thread_pool>(kQueueLines, 1);
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
    auto sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
    sink->set_pattern("%v");  // the caller's "NAME: message", nothing added
    logger_ = std::make_shared<spdlog::async_logger>("imp", std::move(sink), pool_,
                                                     spdlog::async_overflow_policy::overrun_oldest);
    logger_->flush_on(spdlog::level::trace);  // each line reaches the file at once (imp_run tails)
    const char* level = std::getenv("IMP_LOG_LEVEL");
    logger_->set_level(level != nullptr ? spdlog::level::from_str(level) : spdlog::level::info);
  }

  ~Backend() {
    logger_.reset();
    const std::size_t dropped = pool_->overrun_counter();
    pool_.reset();  // writes what is queued, then joins the writer thread
    if (dropped > 0) {
      std::fprintf(stderr, "%s: log: %zu lines dropped (queue full)\n", name_.c_str(), dropped);
    }
  }

  void Write(LogLevel level, const std::string& name, const std::string& message) {
    {
      std::lock_guard<std::mutex> lock(name_mutex_);
      if (name_.empty()) name_ = name;
    }
    logger_->log(LevelOf(level), "{}: {}", name, message);
  }

 private:
  std::shared_ptr<spdlog::details::thread_pool> pool_;
  std::shared_ptr<spdlog::async_logger> logger_;
  std::mutex name_mutex_;
  std::string name_;  ///< The first name logged under, for the dropped-lines line.
};

Backend& TheBackend() {
  static Backend backend;
  return backend;
}

}  // namespace

void Log(LogLevel level, const std::string& name, const std::string& message) {
  TheBackend().Write(level, name, message);
}

}  // namespace imp::runtime
