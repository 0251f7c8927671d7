// imp_run as a supervisor, for real (label "system"): its children never outlive it — killed by
// SIGKILL mid-run, in lockstep and in wall mode, it leaves no process behind after the stated
// bound, each one stopped as by the stop sequence's SIGTERM (parent-death signal) — and option
// and path errors, its own and its recorder's, are usage errors (exit 2) before anything starts.
// DDS domains 190..199.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "run/child_process.h"
#include "support/command.h"

namespace imp {
namespace {

using namespace std::chrono_literals;
using test::CommandResult;
using test::Execute;
using test::ReadText;
using test::WaitUntil;

std::string Bin(const std::string& exe) { return std::string(IMP_BIN_DIR) + "/" + exe; }

// Every child of a killed imp_run has ended within this bound [s]: SIGTERM on the parent's death,
// then each process's own shutdown (DDS teardown included), as after the stop sequence's SIGTERM.
constexpr double kOrphanBound_s = 2.0;

/// imp_run (one law, `clock`) killed by SIGKILL once its run is under way; the orphans, which
/// this test adopts as a subreaper, must all end within kOrphanBound_s, each stopped cleanly.
void ExpectNoOrphansAfterSigkill(const std::string& clock, int domain) {
  ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);  // orphans become this test's children
  const std::string dir = ::testing::TempDir() + "supervise_" + clock;
  Execute("rm -rf " + dir + " && mkdir -p " + dir);
  const std::string status = dir + "/status.json";
  tools::ChildProcess run("imp_run",
                          {Bin("imp_run"), "--law", "pd", "--clock", clock, "--domain",
                           std::to_string(domain), "--logs", dir, "--status-file", status},
                          dir + "/imp_run.log");
  Json s;
  ASSERT_TRUE(WaitUntil(
      [&] {
        s = test::ParseJson(ReadText(status));
        return s.is_object() && s.value("phase", "") == "running";
      },
      90s))
      << ReadText(dir + "/imp_run.log");
  std::this_thread::sleep_for(1s);  // into the task: the arm moving, every stream flowing
  std::map<pid_t, std::string> children;
  for (const auto& [name, p] : s["processes"].items()) children[p["pid"].get<pid_t>()] = name;
  ASSERT_EQ(children.size(), 5u) << s.dump();

  const auto killed = std::chrono::steady_clock::now();
  ASSERT_TRUE(run.Stop(SIGKILL, 5s).has_value());
  std::map<pid_t, double> ended_after_s;
  WaitUntil(
      [&] {
        for (const auto& [pid, name] : children) {
          int ws = 0;
          if (ended_after_s.count(pid) == 0 && waitpid(pid, &ws, WNOHANG) == pid) {
            ended_after_s[pid] =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
            EXPECT_TRUE(WIFEXITED(ws) && WEXITSTATUS(ws) == 0) << name << " ended with " << ws;
          }
        }
        return ended_after_s.size() == children.size();
      },
      std::chrono::milliseconds(static_cast<int>(kOrphanBound_s * 1000)));
  for (const auto& [pid, name] : children) {
    if (ended_after_s.count(pid) == 0) {
      ADD_FAILURE() << name << " (pid " << pid << ") still runs " << kOrphanBound_s
                    << " s after imp_run was killed";
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
      continue;
    }
    std::printf("%s: %s ended %.2f s after imp_run was killed\n", clock.c_str(), name.c_str(),
                ended_after_s[pid]);
    const std::string log = ReadText(dir + "/pd_" + name + ".log");
    EXPECT_NE(log.find(name + ": stopped in mode"), std::string::npos) << log;
  }
}

TEST(Supervision, NoOrphansWhenImpRunIsKilledInLockstep) {
  ExpectNoOrphansAfterSigkill("lockstep", 190);
}

TEST(Supervision, NoOrphansWhenImpRunIsKilledInWallMode) {
  ExpectNoOrphansAfterSigkill("wall", 191);
}

// Each bad option or path is refused with exit 2 and a message naming it, at once: no process
// started, no log folder made ("logs in" is said only once one is).
TEST(Supervision, OptionAndPathErrorsExit2BeforeAnythingStarts) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--peer notanip", "--peer: 'notanip' is not an IPv4 address"},
      {"--interface 999.1.1.1", "--interface: '999.1.1.1' is not an IPv4 address"},
      {"--record /nonexistent/x.mcap", "folder /nonexistent does not exist or is not writable"},
      {"--record-compression brotli", "unknown compression 'brotli'"}};
  for (const auto& [args, message] : cases) {
    const auto start = std::chrono::steady_clock::now();
    const CommandResult r = Execute(Bin("imp_run") + " --law pd --domain 192 " + args);
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << ": " << r.out;
    EXPECT_EQ(r.out.find("logs in"), std::string::npos) << args << ": " << r.out;
    EXPECT_LT(took, 2.0) << args << ": nothing may have started";
  }
  // imp_record's own: the same addresses, and an output folder that cannot take the file.
  const std::vector<std::pair<std::string, std::string>> recorder = {
      {"--output /tmp/x.mcap --peer notanip", "--peer: 'notanip' is not an IPv4 address"},
      {"--output /tmp/x.mcap --interface 999.1.1.1",
       "--interface: '999.1.1.1' is not an IPv4 address"},
      {"--output /nonexistent/x.mcap", "folder /nonexistent does not exist or is not writable"},
      {"--output /tmp/x.mcap --compression brotli", "unknown compression 'brotli'"}};
  for (const auto& [args, message] : recorder) {
    const CommandResult r = Execute(Bin("imp_record") + " --domain 192 " + args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << ": " << r.out;
  }
}

}  // namespace
}  // namespace imp
