// Deployments for real: deploy/imp_deploy brings the five processes up on emulated hosts
// (network namespaces from deploy/hosts.sh) and the scores must equal the one-host run; down
// leaves nothing behind; bad deployment files are refused before anything starts.
// Needs root and `ip netns` (skipped otherwise, except the validation tests).

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/experiment.h"

namespace {

struct CommandResult {
  int status = -1;
  std::string out;  // stdout and stderr
};

CommandResult Execute(const std::string& command) {
  CommandResult r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), p) != nullptr) r.out += buf.data();
  const int ws = pclose(p);
  r.status = WIFEXITED(ws) ? WEXITSTATUS(ws) : -1;
  return r;
}

const std::string kSource = IMP_SOURCE_DIR;
const std::string kDeployments = kSource + "/deploy/deployments/";

std::string TempDir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "deploy_test_" + name;
  Execute("rm -rf '" + dir + "' && mkdir -p '" + dir + "'");
  return dir;
}

std::string ImpDeploy(const std::string& state) {
  return "IMP_RUN=" IMP_RUN_EXE " IMP_DEPLOY_STATE='" + state + "' " + kSource +
         "/deploy/imp_deploy";
}

std::string Namespaces() { return Execute("ip netns list").out; }
bool NoEmulatedHosts() { return Namespaces().find("imp-") == std::string::npos; }

bool Alive(int pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(") ");
  return close != std::string::npos && text[close + 2] != 'Z';
}

// Numbers of the value of "key" in a JSON line (a number or an array of numbers).
std::vector<double> Numbers(const std::string& json, const std::string& key) {
  std::smatch m;
  const std::regex re("\"" + key + "\":(\\[[^\\]]*\\]|[-0-9.eE+]+)");
  std::vector<double> values;
  if (!std::regex_search(json, m, re)) return values;
  std::stringstream items(std::regex_replace(m[1].str(), std::regex("[\\[\\],]"), " "));
  for (double v; items >> v;) values.push_back(v);
  return values;
}

std::string JsonLine(const std::string& out) {
  std::smatch m;
  return std::regex_search(out, m, std::regex("\\{\"law\":[^\\n]*\\}")) ? m[0].str() : "";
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
  // One foreground run; returns its JSON line (fails the test if the run fails).
  std::string Up(const std::string& file, const std::string& law, int domain) {
    const std::string run = TempDir("run_" + std::to_string(domain));
    const CommandResult r =
        Execute(ImpDeploy(state_) + " up " + file + " --law " + law + " --run-dir " + run +
                " -- --domain " + std::to_string(domain) + " --timeout 120");
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(NoEmulatedHosts()) << "after up: " << Namespaces();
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
      ASSERT_FALSE(x.empty()) << key << " missing in " << a;
      ASSERT_EQ(x.size(), y.size()) << key;
      for (size_t i = 0; i < x.size(); ++i) {
        EXPECT_LE(std::fabs(x[i] - y[i]), 1e-9 * std::fabs(x[i])) << key << "[" << i << "]";
      }
    }
    EXPECT_EQ(Numbers(b, "received"), Numbers(b, "expected"));
  }
  std::string state_;
};

// Fast DDS everywhere, unicast initial peers: the shipped files.
TEST_F(DeployTest, TwoEmulatedHostsGiveTheSameNumbersAsOneHost) {
  const std::string one = Up(kDeployments + "one_host.yaml", "pd", 60);
  const std::string two = Up(kDeployments + "two_hosts_netns.yaml", "pd", 61);
  ExpectSameNumbers(one, two);
}

// Cyclone on the sensor host, Fast DDS on the robot host, multicast discovery.
TEST_F(DeployTest, MixedVendorsWithMulticastDiscoveryGiveTheSameNumbers) {
  const std::string dir = TempDir("mixed");
  std::ifstream in(kDeployments + "two_hosts_netns.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = std::regex_replace(text, std::regex("discovery: unicast"), "discovery: multicast");
  text =
      std::regex_replace(text, std::regex("\\{host: sensor\\}"), "{host: sensor, vendor: cyclone}");
  text = std::regex_replace(text, std::regex("\\.\\./config/"), kSource + "/deploy/config/");
  std::ofstream(dir + "/mixed.yaml") << text;
  const std::string one = Up(kDeployments + "one_host.yaml", "tanhd", 62);
  const std::string two = Up(dir + "/mixed.yaml", "tanhd", 63);
  ExpectSameNumbers(one, two);
}

// Wall clock across routed hosts with 1 ms +- 0.2 ms on the link (deploy/link_relay.py).
TEST_F(DeployTest, WallModeWithInjectedDelayCompletes) {
  const std::string run = TempDir("delay");
  const CommandResult r =
      Execute(ImpDeploy(state_) + " up " + kDeployments +
              "two_hosts_delay.yaml --law pd --run-dir " + run + " -- --domain 65 --timeout 120");
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string json = JsonLine(r.out);
  EXPECT_EQ(Numbers(json, "received"), Numbers(json, "expected")) << json;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.out, m, std::regex("link_relay: ([0-9]+) packets passed, 0 dropped, delay mean ([0-9.]+)")))
      << r.out;
  const double mean_ms = std::stod(m[2].str());
  std::printf(
      "across the delayed link: %s packets, mean delay %.3f ms, joint_io latency p50 %.0f "
      "us, p99 %.0f us, deadline misses %.0f\n",
      m[1].str().c_str(), mean_ms, Numbers(json, "latency_p50_us").at(0),
      Numbers(json, "latency_p99_us").at(0), Numbers(json, "deadline_missed").at(0));
  EXPECT_GT(std::stol(m[1].str()), 1000);
  EXPECT_GE(mean_ms, 0.95);  // never early
  EXPECT_LE(mean_ms, 5.0);   // a userspace relay on a loaded 2-vCPU machine adds some
  EXPECT_TRUE(NoEmulatedHosts()) << Namespaces();
}

TEST_F(DeployTest, DownLeavesNoProcessAndNoNamespace) {
  const std::string run = TempDir("detached");
  const CommandResult up = Execute(ImpDeploy(state_) + " up " + kDeployments +
                                   "two_hosts_netns.yaml --detach --law all --run-dir " + run +
                                   " -- --domain 64 --clock wall");  // 10 s per law
  ASSERT_EQ(up.status, 0) << up.out;
  const CommandResult status = Execute(ImpDeploy(state_) + " status");
  EXPECT_EQ(status.status, 0) << status.out;
  std::vector<int> pids;
  const std::regex line("(\\w+) +pid +([0-9]+) alive mode (ready|running)");
  for (std::sregex_iterator it(status.out.begin(), status.out.end(), line), end; it != end; ++it) {
    pids.push_back(std::stoi((*it)[2].str()));
  }
  EXPECT_EQ(pids.size(), 5u) << status.out;
  // Unicast discovery: no multicast group joined on the robot host (224.0.0.1 is the kernel's).
  const std::string igmp = Execute("ip netns exec imp-robot cat /proc/net/igmp").out;
  EXPECT_EQ(std::regex_search(igmp, std::regex("\\t\\t\\t\\t(?!010000E0)[0-9A-F]{8}")), false)
      << igmp;

  const CommandResult down = Execute(ImpDeploy(state_) + " down");
  EXPECT_EQ(down.status, 0) << down.out;
  EXPECT_NE(down.out.find("processes left: 0"), std::string::npos) << down.out;
  for (int pid : pids) EXPECT_FALSE(Alive(pid)) << "pid " << pid;
  EXPECT_TRUE(NoEmulatedHosts()) << Namespaces();
  EXPECT_EQ(Execute(ImpDeploy(state_) + " status").status, 3);
  EXPECT_EQ(Execute("ls /dev/shm | grep -ci fastrtps").out, "0\n");
}

// Validation needs no root: nothing is started, the error names the key or the file.
struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  const char* message;
};

class DeployValidationTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(DeployValidationTest, FailsBeforeAnythingStarts) {
  const BadCase& c = GetParam();
  const std::string dir = TempDir(std::string("bad_") + c.name);
  std::ifstream in(kDeployments + "two_hosts_netns.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = std::regex_replace(text, std::regex("\\.\\./config/"), kSource + "/deploy/config/");
  ASSERT_NE(text.find(c.from), std::string::npos);
  text.replace(text.find(c.from), std::string(c.from).size(), c.to);
  const std::string file = dir + "/bad.yaml";
  std::ofstream(file) << text;
  const std::string before = Namespaces();
  const CommandResult r =
      Execute(ImpDeploy(dir + "/state") + " up " + file + " --run-dir " + dir + "/run");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(file), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(c.message), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nothing was started"), std::string::npos) << r.out;
  EXPECT_EQ(Namespaces(), before);
  struct stat st {};
  EXPECT_NE(stat((dir + "/run").c_str(), &st), 0) << "run folder created";
}

INSTANTIATE_TEST_SUITE_P(
    Deployments, DeployValidationTest,
    ::testing::Values(BadCase{"unknown_component", "  trajectory_generator: {host: robot}",
                              "  trajectory_generatr: {host: robot}",
                              "components.trajectory_generatr: unknown key"},
                      BadCase{"undefined_host", "force_sensor: {host: sensor}",
                              "force_sensor: {host: sensr}",
                              "components.force_sensor.host: host 'sensr' is used but not defined"},
                      BadCase{"missing_config", "config/paper_experiment.yaml",
                              "config/no_such_file.yaml",
                              "config: file '" IMP_SOURCE_DIR
                              "/deploy/config/no_such_file.yaml' does not exist"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

}  // namespace

namespace {

// Network faults between the sensor host (force_sensor) and the robot host (everything else),
// in wall mode, judged by the plant's ground truth like the system tests' fault injection. Each
// test creates its namespaces through imp_deploy, which removes them on every exit path, and
// the fixture removes whatever a crashed run left.
class NetworkFaultTest : public DeployTest {
 protected:
  // Runs `deployment` (a file under deploy/deployments, or a path) with `link` replacing the
  // link line if given; returns the JSON line and, in `out`, the whole output.
  std::string Run(const std::string& deployment, const std::string& link, int domain,
                  const std::string& imp_run_args, std::string* out) {
    std::string file = deployment;
    if (!link.empty()) {
      const std::string dir = TempDir("link_" + std::to_string(domain));
      std::ifstream in(kDeployments + deployment);
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      text = std::regex_replace(text, std::regex("link: \\{[^}]*\\}"), link);
      text = std::regex_replace(text, std::regex("\\.\\./config/"), kSource + "/deploy/config/");
      file = dir + "/" + deployment;
      std::ofstream(file) << text;
    } else {
      file = kDeployments + deployment;
    }
    const CommandResult r =
        Execute(ImpDeploy(state_) + " up " + file + " --law pd --run-dir " +
                TempDir("run_" + std::to_string(domain)) + " -- --domain " +
                std::to_string(domain) + " --clock wall --timeout 60 " + imp_run_args);
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(NoEmulatedHosts()) << "after up: " << Namespaces();
    *out = r.out;
    return JsonLine(r.out);
  }
  static std::string Text(const std::string& json, const std::string& key) {
    std::smatch m;
    return std::regex_search(json, m, std::regex("\"" + key + "\":\"([^\"]*)\"")) ? m[1].str() : "";
  }
  static double Number(const std::string& json, const std::string& key, size_t i = 0) {
    const std::vector<double> v = Numbers(json, key);
    EXPECT_GT(v.size(), i) << key << " missing in " << json;
    return v.size() > i ? v[i] : NAN;
  }
};

constexpr double kH = 0.0025;

// Cut: the Wrench stops arriving, so the controller holds the arm (stale input: 8 periods old
// for 3 cycles, within 12 periods of the cut); restoring the link does not resume motion, only
// the re-arm does, and then the arm tracks again.
TEST_F(NetworkFaultTest, LinkCutHoldsTheArmUntilRearmedAfterRestore) {
  std::string out;
  const std::string j = Run("two_hosts_netns.yaml", "", 186,
                            "--at '1.5:ip -n imp-sw link set p-sensor down' "
                            "--at '2.0:ip -n imp-sw link set p-sensor up' --rearm 3.0",
                            &out);
  ASSERT_FALSE(j.empty()) << out;
  std::printf(
      "link cut at t = %.3f s (+%.1f ms for ip): held by %s %.1f ms later, drop %.2f mm, |tau| "
      "max %.1f / %.1f N·m; re-armed at %.3f s, max |xi| 1.5 s after %.2f mm\n",
      Number(j, "fault_at_s"), 1e3 * Number(j, "fault_window_s"), Text(j, "safe_by").c_str(),
      1e3 * Number(j, "fault_safe_after_s"), 1e3 * Number(j, "fault_drop_m"),
      Number(j, "fault_tau_max_Nm", 0), Number(j, "fault_tau_max_Nm", 1), Number(j, "rearm_at_s"),
      1e3 * Number(j, "xi_max_after_rearm_m"));
  EXPECT_EQ(Text(j, "safe_by"), "impedance_controller") << j;
  EXPECT_GE(Number(j, "fault_safe_after_s"), 0.0) << j;
  // The link goes down somewhere while `ip` runs (fault_window_s, tens of ms here).
  EXPECT_LE(Number(j, "fault_safe_after_s"), 12 * kH + Number(j, "fault_window_s")) << j;
  EXPECT_LT(Number(j, "fault_drop_m"), 0.01) << j;
  EXPECT_LE(Number(j, "fault_tau_max_Nm", 0), 150.0);
  EXPECT_LE(Number(j, "fault_tau_max_Nm", 1), 15.0);
  // Restored 0.5 s after the cut, still held 1 s later when the re-arm is sent.
  EXPECT_EQ(Number(j, "controller_mode_before_rearm"), 3.0) << j;
  EXPECT_EQ(Number(j, "controller_mode"), 2.0) << j;
  EXPECT_NE(Text(j, "controller_reason").find("re-armed at t="), std::string::npos) << j;
  EXPECT_EQ(Number(j, "joint_io_mode"), 2.0) << j;
  EXPECT_GT(Number(j, "xi_max_after_rearm_m"), 0.0) << j;
  EXPECT_LT(Number(j, "xi_max_after_rearm_m"), 0.01) << j;
  EXPECT_EQ(Numbers(j, "received"), Numbers(j, "expected")) << j;
}

// What a lossy or slow link may do: go on with its effects counted and the impedance error like a
// one-host wall run, or end in the controller's safe hold for a stale input (or joint_io's for
// missed commands) with the arm held; never a torque beyond Table 1. Returns true if it held.
bool ExpectRunningOrHeld(const std::string& j) {
  const double lockstep =
      imp::RunExperiment(imp::LoadSystemConfig(IMP_DEFAULT_CONFIG), imp::Law::kPd).xi_L2_m;
  const std::vector<double> tau = Numbers(j, "truth_tau_max_Nm");
  EXPECT_EQ(tau.size(), 2u) << j;
  if (tau.size() == 2) {
    EXPECT_LE(tau[0], 150.0);
    EXPECT_LE(tau[1], 15.0);
  }
  if (j.find("\"safe_by\":\"\"") != std::string::npos) {  // nobody held
    EXPECT_EQ(Numbers(j, "controller_mode"), std::vector<double>{2.0}) << j;
    EXPECT_EQ(Numbers(j, "joint_io_mode"), std::vector<double>{2.0}) << j;
    const std::vector<double> xi = Numbers(j, "xi_L2_m");
    EXPECT_FALSE(xi.empty()) << j;
    if (!xi.empty()) {
      EXPECT_NEAR(xi[0], lockstep, 0.25 * lockstep) << j;
    }
    return false;
  }
  const bool stale = j.find("stale Wrench or CartesianSetpoint") != std::string::npos;
  const bool missed = j.find("commands missed their deadline") != std::string::npos;
  EXPECT_TRUE(stale || missed) << j;
  const std::vector<double> drop = Numbers(j, "safe_drop_m");
  EXPECT_FALSE(drop.empty()) << j;
  if (!drop.empty()) {
    EXPECT_LT(drop[0], 0.01) << j;
  }
  return true;
}

// 20 % loss each way: a Wrench is lost with p = 0.2, the controller's stale hold needs about 10
// in a row (p ≈ 1e-7 per cycle, 4e-4 per run), so the loss model alone says the task goes on,
// with the losses counted as deadline misses (2 in a row, p = 0.04, exceed the 2 h deadline).
// The userspace relay itself stalls under load on this 2-vCPU VM (a burst of delayed packets
// is a stale input), so a safe hold for that reason is accepted too.
TEST_F(NetworkFaultTest, TwentyPercentLossIsCountedAndEitherRunsOrHolds) {
  std::string out;
  const std::string j = Run("two_hosts_delay.yaml",
                            "link: {delay_ms: 0.0, jitter_ms: 0.0, loss: 0.2}", 187, "", &out);
  ASSERT_FALSE(j.empty()) << out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      out, m, std::regex("link_relay: ([0-9]+) packets passed, ([0-9]+) dropped")))
      << out;
  const double passed = std::stod(m[1].str()), dropped = std::stod(m[2].str());
  const bool held = ExpectRunningOrHeld(j);
  std::printf(
      "20%% loss: %.0f packets passed, %.0f dropped (%.1f %%); controller deadline misses "
      "%.0f, xi_L2 %.3f mm, %s: %s\n",
      passed, dropped, 100 * dropped / (passed + dropped),
      Number(j, "impedance_controller_deadline_missed"), 1e3 * Number(j, "xi_L2_m"),
      held ? "held" : "ran", Text(j, "controller_reason").c_str());
  EXPECT_NEAR(dropped / (passed + dropped), 0.2, 0.03);
  EXPECT_GE(Number(j, "impedance_controller_deadline_missed"), 20.0) << j;
}

// 10 ms each way (4 periods): samples keep arriving every period, only late, so no arrival-age
// check or DDS deadline can see it (hosts share no clock by design); the controller works on a
// force 20 ms old (plant → sensor → controller). Its outcome checks (contact force, impedance
// error) are then what must catch an unstable contact.
TEST_F(NetworkFaultTest, TenMillisecondDelayEitherRunsOrHolds) {
  std::string out;
  const std::string j = Run("two_hosts_delay.yaml",
                            "link: {delay_ms: 10.0, jitter_ms: 0.0, loss: 0.0}", 188, "", &out);
  ASSERT_FALSE(j.empty()) << out;
  const bool held = ExpectRunningOrHeld(j);
  std::printf("10 ms delay: controller deadline misses %.0f, xi_L2 %.3f mm, f_max %.1f N, %s: %s\n",
              Number(j, "impedance_controller_deadline_missed"), 1e3 * Number(j, "xi_L2_m"),
              Number(j, "f_max_N"), held ? "held" : "ran", Text(j, "controller_reason").c_str());
}

}  // namespace
