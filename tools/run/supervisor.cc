#include "run/supervisor.h"

#include <signal.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "imp/error.h"

namespace imp::tools {

using namespace std::chrono_literals;

namespace {

// Field 22 of /proc/PID/stat (the start time in clock ticks); "" if the process is gone or a
// zombie (its parent has not reaped it yet: it has ended all the same).
std::string StartTimeOf(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t name_end = stat.rfind(") ");
  if (name_end == std::string::npos) return "";
  std::istringstream fields(stat.substr(name_end + 2));
  std::string field, state;
  fields >> state;  // field 3
  if (state == "Z" || state == "X") return "";
  for (int i = 4; i <= 22 && fields >> field; ++i) continue;  // to field 22
  return field;
}

}  // namespace

Supervisor::Supervisor(std::vector<ChildSpec> start_order, std::vector<std::string> stop_order,
                       runtime::StopSignal& stop)
    : specs_(std::move(start_order)), stop_order_(std::move(stop_order)), stop_(stop) {
  for (const ChildSpec& s : specs_)
    children_.push_back(std::make_unique<ChildProcess>(s.name, s.argv, s.log_path));
}

Supervisor::~Supervisor() {
  bool running = false;
  for (auto& c : children_) running = running || (c->running() && !Gone(c->name()));
  if (stopped_ || !running) return;
  std::fprintf(stderr, "imp_run: stopping the processes in stop order\n");
  const std::string failures = Stop();
  if (!failures.empty()) std::fprintf(stderr, "imp_run: %s", failures.c_str());
}

void Supervisor::StartRecorder(const std::string& exe, const std::vector<std::string>& common,
                               const std::string& output, const std::string& compression,
                               const std::string& log_path) {
  recorder_ = std::make_unique<RecorderChild>(exe, common, output, compression, log_path);
}

void Supervisor::StartLive(const std::string& exe, const std::vector<std::string>& common,
                           const std::vector<std::string>& own, const std::string& log_path) {
  live_ = std::make_unique<LiveChild>(exe, common, own, log_path);
  if (!live_->failure().empty()) NoteObserverFailure("live", live_->failure());
}

void Supervisor::WatchExternal(const std::string& name, pid_t pid, bool run_needs_it) {
  if (run_needs_it) needed_.insert(name);
  const std::string start = StartTimeOf(pid);
  if (start.empty()) {
    NoteObserverFailure(name, name + " (pid " + std::to_string(pid) + ") is not running");
    return;
  }
  external_.push_back({name, pid, start});
}

std::string Supervisor::ObserverFailure(const std::string& name) const {
  for (const auto& [who, what] : observer_failures_) {
    if (who == name) return what;
  }
  return "";
}

void Supervisor::NoteObserverFailure(const std::string& name, const std::string& what) {
  if (!ObserverFailure(name).empty()) return;  // the first one counts
  observer_failures_.emplace_back(name, what);
  if (needed_.count(name) != 0) {
    std::fprintf(stderr, "imp_run: %s\nimp_run: the control run cannot go on without the %s\n",
                 what.c_str(), name.c_str());
    return;
  }
  std::fprintf(stderr, "imp_run: %s\nimp_run: the control run goes on without the %s\n",
               what.c_str(), name == "live" ? "live view" : name.c_str());
}

ChildProcess* Supervisor::Find(const std::string& name) {
  for (auto& c : children_) {
    if (c->name() == name) return c.get();
  }
  return nullptr;
}

void Supervisor::Check() {
  if (recorder_ && recorder_failure().empty()) {
    try {
      recorder_->Check();
    } catch (const Error& e) {
      if (!recorder_->Ready()) throw;     // before the run command: nothing has started yet
      const std::string what = e.what();  // one line for the JSON: how, and where its log is
      std::fprintf(stderr, "imp_run: %s", e.what());
      NoteObserverFailure("recorder", what.substr(0, what.find(":\n")));
    }
  }
  if (live_ && live_->Check()) NoteObserverFailure("live", live_->failure());
  for (const External& e : external_) {
    if (ObserverFailure(e.name).empty() && StartTimeOf(e.pid) != e.start_time)
      NoteObserverFailure(e.name,
                          e.name + " (pid " + std::to_string(e.pid) + ") ended during the run");
  }
  for (auto& c : children_) {
    if (Gone(c->name())) continue;  // ended by the fault injection
    if (auto how = c->Poll()) {
      throw Error(c->name() + " ended early (" + *how + "); last lines of " + c->log_path() +
                  ":\n" + c->LogTail(8));
    }
  }
}

void Supervisor::WaitUntil(const std::function<bool()>& done, double timeout_s,
                           const std::string& what, const std::function<std::string()>& why) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (each_poll_) each_poll_();
    Check();
    if (stop_.requested()) throw Error("interrupted");
    if (std::chrono::steady_clock::now() > until)
      throw Error("timed out " + what + (why ? why() : std::string()));
    stop_.WaitFor(20ms);  // children report through DDS and waitpid; re-check at 50 Hz
  }
}

void Supervisor::Signal(const std::string& name, int signal) {
  if (ChildProcess* c = Find(name)) c->Signal(signal);
}

void Supervisor::Kill(const std::string& name) {
  Signal(name, SIGKILL);
  gone_.insert(name);
}

void Supervisor::Restart(const std::string& name, const std::string& log_path) {
  for (size_t i = 0; i < children_.size(); ++i) {
    if (children_[i]->name() != name) continue;
    children_[i] = std::make_unique<ChildProcess>(name, specs_[i].argv, log_path);
    gone_.erase(name);
  }
}

std::vector<std::string> Supervisor::Running() const {
  std::vector<std::string> names;
  for (const auto& c : children_) {
    if (!Gone(c->name())) names.push_back(c->name());
  }
  return names;
}

std::string Supervisor::Stop() {
  if (stopped_) return "";
  stopped_ = true;
  std::string failures;
  for (const std::string& name : stop_order_) {
    ChildProcess* c = Find(name);
    if (c == nullptr || Gone(name)) continue;
    // DDS teardown can wait for a departed peer's lease (about 10 s): allow 30 s, and say so
    // when it took long.
    const auto asked = std::chrono::steady_clock::now();
    const auto status = c->Stop(SIGTERM, 30s);
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
    if (took > 2.0) std::fprintf(stderr, "imp_run: %s took %.1f s to stop\n", name.c_str(), took);
    if (!status) {
      std::fprintf(stderr, "imp_run: %s did not stop within 30 s of SIGTERM: killed\n",
                   name.c_str());
      // gdb lists the main thread last: the log's tail shows where the stop hung.
      const bool dumped = c->DumpStacks();
      c->Stop(SIGKILL, 5s);
      failures += name + " did not stop within 30 s of SIGTERM\n";
      if (dumped) failures += c->LogTail(40);
    } else if (*status != 0) {
      failures += name + " exited with status " + std::to_string(*status) + ":\n" + c->LogTail(8);
    }
  }
  // After the processes: the whole run is recorded. One that ended early was reported then.
  if (recorder_ && recorder_failure().empty()) failures += recorder_->Stop();
  if (live_) {
    live_->Stop();
    if (!live_->failure().empty()) NoteObserverFailure("live", live_->failure());
  }
  return failures;
}

}  // namespace imp::tools
