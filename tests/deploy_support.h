#pragma once

// Helpers of the deployment tests (deploy_test.cc, deploy_network_test.cc): running commands,
// imp_deploy with a private state folder, reading imp_run's JSON line, and a fixture that
// removes every emulated host before and after each test. Emulated hosts are namespaces
// $IMP_NETNS_PREFIX<name> (ctest sets a prefix of this suite's own, see tests/CMakeLists.txt).

#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/command.h"

namespace imp::deploy_test {

using test::CommandResult;
using test::Execute;

inline const std::string kSource = IMP_SOURCE_DIR;
inline const std::string kDeployments = kSource + "/deploy/deployments/";

inline std::string TempDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "deploy_test_" + name;
  Execute("rm -rf '" + dir + "' && mkdir -p '" + dir + "'");
  return dir;
}

inline std::string ImpDeploy(const std::string& state) {
  return "IMP_RUN=" IMP_RUN_EXE " IMP_DEPLOY_STATE='" + state + "' " + kSource +
         "/deploy/imp_deploy";
}

/// Prefix of the emulated hosts' namespaces (deploy/hosts.sh's IMP_NETNS_PREFIX).
inline std::string NetnsPrefix() {
  const char* p = std::getenv("IMP_NETNS_PREFIX");
  return p != nullptr && *p != '\0' ? p : "imp-";
}
/// Namespace of emulated host `host` ("sw": the switch).
inline std::string Netns(const std::string& host) { return NetnsPrefix() + host; }

inline std::string Namespaces() { return Execute("ip netns list").out; }
/// True when no namespace of this suite's prefix exists.
inline bool NoEmulatedHosts() {
  std::istringstream lines(Namespaces());
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(NetnsPrefix(), 0) == 0) return false;
  }
  return true;
}

inline bool Alive(int pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(") ");
  return close != std::string::npos && text[close + 2] != 'Z';
}

/// Pids of the processes whose environment has the entry `entry` ("NAME=VALUE"): what
/// imp_deploy started with IMP_DEPLOY_STATE of one test (every process it starts inherits it,
/// on emulated hosts too), so that leftovers of that test can be told from other suites'.
inline std::vector<int> ProcessesWithEnv(const std::string& entry) {
  std::vector<int> pids;
  DIR* proc = opendir("/proc");
  if (proc == nullptr) return pids;
  for (const dirent* e = readdir(proc); e != nullptr; e = readdir(proc)) {
    const int pid = std::atoi(e->d_name);
    if (pid <= 0 || !Alive(pid)) continue;
    std::ifstream in("/proc/" + std::string(e->d_name) + "/environ");
    for (std::string item; std::getline(in, item, '\0');) {
      if (item == entry) {
        pids.push_back(pid);
        break;
      }
    }
  }
  closedir(proc);
  return pids;
}

/// Command lines of `pids`, one a line (for failure messages).
inline std::string CommandLines(const std::vector<int>& pids) {
  std::string out;
  for (int pid : pids) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline");
    std::string line((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::replace(line.begin(), line.end(), '\0', ' ');
    out += std::to_string(pid) + ": " + line + "\n";
  }
  return out;
}

/// The value of "key" in the JSON line `json` as numbers (a number or an array of numbers);
/// empty if absent or `json` is not JSON.
inline std::vector<double> Numbers(const std::string& json, const std::string& key) {
  const Json j = test::ParseJson(json);
  std::vector<double> values;
  if (!j.is_object() || !j.contains(key)) return values;
  const Json& v = j[key];
  if (v.is_number()) values.push_back(v.get<double>());
  for (const Json& item : v.is_array() ? v : Json::array()) {
    if (item.is_number()) values.push_back(item.get<double>());
  }
  return values;
}

/// The first line of `out` that is a JSON object with a "law" (imp_run's or imp_reproduce's);
/// empty if none.
inline std::string JsonLine(const std::string& out) {
  for (const std::string& line : test::JsonLines(out)) {
    const Json j = test::ParseJson(line);
    if (j.is_object() && j.contains("law")) return line;
  }
  return "";
}

class DeployTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (geteuid() != 0) GTEST_SKIP() << "emulated hosts need root";
    if (Execute("ip netns list").status != 0) GTEST_SKIP() << "'ip netns' is not available";
    state_ = TempDir(std::string("state_") +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    Cleanup();  // what a crashed earlier run may have left
    ASSERT_TRUE(NoEmulatedHosts()) << Namespaces();
  }
  void TearDown() override {
    if (!state_.empty()) Cleanup();
  }
  void Cleanup() {
    Execute(ImpDeploy(state_) + " down");
    Execute(kSource + "/deploy/hosts.sh destroy robot sensor");
  }
  // One foreground run; returns its JSON line (fails the test if the run fails). `extra`: more
  // imp_run options. The output is kept in last_, the run folder in run_.
  std::string Up(const std::string& file, const std::string& law, int domain,
                 const std::string& extra = "") {
    const std::string run = TempDir("run_" + std::to_string(domain));
    run_ = run;
    last_ = Execute(ImpDeploy(state_) + " up " + file + " --law " + law + " --run-dir " + run +
                    " -- --domain " + std::to_string(domain) + " --timeout 120 " + extra);
    const CommandResult& r = last_;
    EXPECT_EQ(r.status, 0) << r.out;
    if (expect_hosts_gone_) {
      EXPECT_TRUE(NoEmulatedHosts()) << "after up: " << Namespaces();
    }
    for (const char* c :
         {"plant", "force_sensor", "joint_io", "trajectory_generator", "impedance_controller"}) {
      struct stat st {};
      EXPECT_EQ(stat((run + "/" + law + "_" + c + ".log").c_str(), &st), 0) << c;
    }
    struct stat st {};
    EXPECT_EQ(stat((run + "/resolved.yaml").c_str(), &st), 0);
    return JsonLine(r.out);
  }
  void ExpectSameNumbers(const std::string& a, const std::string& b) {
    ASSERT_FALSE(a.empty());
    ASSERT_FALSE(b.empty());
    for (const char* key : {"xi_L2_m", "xi_dot_L2_m_s", "f_max_N", "tau_peak_Nm", "tau_rms_Nm",
                            "x_final_m", "samples", "received"}) {
      const std::vector<double> x = Numbers(a, key), y = Numbers(b, key);
      if (x.empty() && std::string(key) == "received") continue;  // in-process: no transport
      ASSERT_FALSE(x.empty()) << key << " missing in " << a;
      ASSERT_EQ(x.size(), y.size()) << key;
      for (size_t i = 0; i < x.size(); ++i) {
        EXPECT_LE(std::fabs(x[i] - y[i]), 1e-9 * std::fabs(x[i])) << key << "[" << i << "]";
      }
    }
    EXPECT_EQ(Numbers(b, "received"), Numbers(b, "expected"));
  }
  /// imp_deploy's processes of this test still alive (see ProcessesWithEnv).
  std::vector<int> OwnProcesses() const { return ProcessesWithEnv("IMP_DEPLOY_STATE=" + state_); }
  std::string state_;
  CommandResult last_;             ///< output of the last Up
  std::string run_;                ///< run folder of the last Up
  bool expect_hosts_gone_ = true;  ///< false when the test made hosts of its own
};

/// JSON line of the in-process reproduction (imp_reproduce, beside imp_run) of `law`: the
/// one-host numbers without any transport, which lockstep runs equal to 1e-9.
inline std::string InProcess(const std::string& law) {
  std::string exe = IMP_RUN_EXE;
  exe.replace(exe.rfind("imp_run"), 7, "imp_reproduce");
  return JsonLine(Execute(exe + " --json --law " + law).out);
}

/// Reads a whole file ("" if it cannot be read).
inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// A shipped deployment with replacements applied and its ../config/ paths made absolute,
/// written to `dir`/NAME.yaml; returns the new file's path.
inline std::string DeploymentVariant(const std::string& shipped, const std::string& dir,
                                     const std::vector<std::pair<std::string, std::string>>& edits,
                                     const std::string& appended = "") {
  std::string text = ReadFile(kDeployments + shipped);
  text = std::regex_replace(text, std::regex("\\.\\./config/"), kSource + "/deploy/config/");
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from << " not in " << shipped;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const std::string path = dir + "/" + shipped;
  std::ofstream(path) << text << appended;
  return path;
}

// Waits (at most 90 s) until imp_run's status file in the run folder `run` shows the phase
// "running" (every process ready, the run command sent); false if it did not.
inline bool WaitUntilRunning(const std::string& run) {
  return test::WaitUntil(
      [&] {
        const Json s = test::ParseJson(ReadFile(run + "/status.json"));
        return s.is_object() && s.value("phase", "") == "running";
      },
      std::chrono::seconds(90));
}

}  // namespace imp::deploy_test
