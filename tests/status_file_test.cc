// imp_run --status-file: the JSON imp_deploy reads (phase, law, pid, each process with its
// mode), written whole and parseable also when a path needs escaping, at most twice a second.

#include "run/status_file.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace imp::tools {
namespace {

nlohmann::json Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return nlohmann::json::parse(s.str());
}

TEST(StatusFile, EachProcessWithItsModeAndEscapedLogPath) {
  const std::string dir = ::testing::TempDir();
  const std::string path = dir + "/status_" + std::to_string(getpid()) + ".json";
  const std::string log = dir + "/a \"quoted\" \\ log_" + std::to_string(getpid()) + ".log";
  std::vector<std::unique_ptr<ChildProcess>> children;
  children.push_back(std::make_unique<ChildProcess>(
      "joint_io", std::vector<std::string>{"/bin/sleep", "30"}, log));
  children.push_back(
      std::make_unique<ChildProcess>("plant", std::vector<std::string>{"/bin/sleep", "30"}, log));
  msg::Diagnostics d;
  d.mode = msg::Mode::kSafeStop;
  d.deadline_missed = 5;
  d.liveliness_lost = 1;
  StatusFile status(path);
  status.Update("running", "pd", children, {{"joint_io", d}}, true);
  const nlohmann::json s = Read(path);
  EXPECT_EQ(s["phase"], "running");
  EXPECT_EQ(s["law"], "pd");
  EXPECT_EQ(s["imp_run_pid"], getpid());
  const nlohmann::json& jio = s["processes"]["joint_io"];
  EXPECT_EQ(jio["pid"], children[0]->pid());
  EXPECT_EQ(jio["alive"], true);
  EXPECT_EQ(jio["exit_status"], -1);
  EXPECT_EQ(jio["log"], log);
  EXPECT_EQ(jio["mode"], "safe_stop");
  EXPECT_EQ(jio["deadline_missed"], 5);
  EXPECT_EQ(jio["liveliness_lost"], 1);
  EXPECT_FALSE(s["processes"]["plant"].contains("mode"));  // no Diagnostics from it yet

  // Within 0.5 s only a forced update is written.
  status.Update("stopping", "pd", children, {}, false);
  EXPECT_EQ(Read(path)["phase"], "running");
  status.Update("done", "pd", children, {}, true);
  EXPECT_EQ(Read(path)["phase"], "done");
  for (auto& c : children) c->Stop(SIGKILL, std::chrono::seconds(5));
  std::remove(path.c_str());
  std::remove(log.c_str());
}

}  // namespace
}  // namespace imp::tools
