#include "run/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>
#include <thread>

#include "imp/error.h"

namespace imp::tools {

ChildProcess::ChildProcess(std::string name, const std::vector<std::string>& argv,
                           const std::string& log_path)
    : name_(std::move(name)), log_path_(log_path) {
  const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) throw Error(log_path + ": cannot create log: " + std::strerror(errno));
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) {
    ::close(log);
    throw Error("cannot fork for " + name_ + ": " + std::strerror(errno));
  }
  if (pid_ == 0) {  // child: unblock the signals the parent's StopSignal blocked
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(126);  // the parent died before the line above: no orphan
    sigset_t all;
    sigfillset(&all);
    pthread_sigmask(SIG_UNBLOCK, &all, nullptr);
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
    close_range(3, ~0U, 0);  // not the launcher's DDS sockets: the child is its own participant
    execv(args[0], args.data());
    dprintf(STDERR_FILENO, "cannot execute %s: %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  ::close(log);
  running_ = true;
}

ChildProcess::~ChildProcess() {
  if (!running_ || Stop(SIGTERM, kStopTimeout)) return;
  std::fprintf(stderr, "imp_run: %s (pid %d) did not stop within %lld s of SIGTERM: killed\n",
               name_.c_str(), static_cast<int>(pid_), static_cast<long long>(kStopTimeout.count()));
  DumpStacks();
  kill(pid_, SIGKILL);
  int ws = 0;
  waitpid(pid_, &ws, 0);
}

bool ChildProcess::DumpStacks() const {
  if (!running_) return false;
  // gdb, not a signal: a process stuck in a library's teardown may not run a handler.
  const std::string command =
      "command -v gdb >/dev/null 2>&1 && timeout 20 gdb -p " + std::to_string(pid_) +
      " -batch -nx -ex 'thread apply all bt 30' >>'" + log_path_ + "' 2>&1 </dev/null";
  const bool written = std::system(command.c_str()) == 0;
  std::fprintf(stderr, "imp_run: %s: stacks of its threads %s %s\n", name_.c_str(),
               written ? "appended to" : "could not be written to", log_path_.c_str());
  return written;
}

void ChildProcess::Record(int ws) {
  running_ = false;
  status_ = WIFEXITED(ws) ? WEXITSTATUS(ws) : 128 + WTERMSIG(ws);
}

std::optional<std::string> ChildProcess::Poll() {
  if (running_) {
    int ws = 0;
    if (waitpid(pid_, &ws, WNOHANG) == pid_) Record(ws);
  }
  if (running_) return std::nullopt;
  return status_ >= 128 ? "killed by signal " + std::to_string(status_ - 128)
                        : "exit status " + std::to_string(status_);
}

ChildProcess::Usage ChildProcess::ResourceUsage() const {
  Usage u;
  if (!running_) return u;
  const std::string proc = "/proc/" + std::to_string(pid_);
  std::ifstream stat(proc + "/stat");
  std::string line;
  std::getline(stat, line);
  const size_t paren = line.rfind(')');  // fields after the command name
  if (paren != std::string::npos) {
    std::istringstream fields(line.substr(paren + 2));
    std::string f;
    unsigned long long utime = 0, stime = 0;
    for (int i = 3; i <= 15 && fields >> f; ++i) {
      if (i == 14) utime = std::stoull(f);
      if (i == 15) stime = std::stoull(f);
    }
    u.cpu_s = static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
  }
  std::ifstream status(proc + "/status");
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) u.peak_rss_mib = std::stod(line.substr(6)) / 1024.0;
  }
  return u;
}

void ChildProcess::Signal(int signal) {
  if (running_) kill(pid_, signal);
}

std::optional<int> ChildProcess::Stop(int signal, std::chrono::milliseconds timeout) {
  if (!running_) return status_;
  kill(pid_, signal);
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (running_ && std::chrono::steady_clock::now() < until) {
    Poll();
    // waitpid has no timeout; poll the child's state at 100 Hz while it shuts down.
    if (running_) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (running_) return std::nullopt;
  return status_;
}

std::string ChildProcess::LogTail(int lines) const {
  std::ifstream in(log_path_);
  std::deque<std::string> tail;
  for (std::string line; std::getline(in, line);) {
    tail.push_back(line);
    if (static_cast<int>(tail.size()) > lines) tail.pop_front();
  }
  std::string out;
  for (const std::string& l : tail) out += "    " + l + "\n";
  return out;
}

}  // namespace imp::tools
