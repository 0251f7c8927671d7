// Deployments for real: deploy/imp_deploy brings the five processes up on emulated hosts
// (network namespaces from deploy/hosts.sh) and the scores must equal the one-host run; wall
// mode across a delayed link (Wrench latency, deadlines set by the deployment); down leaves
// nothing behind; bad deployment files are refused before anything starts.
// Needs root and `ip netns` (skipped otherwise, except the validation tests).

#include "deploy_support.h"

namespace {

using namespace imp::deploy_test;

// Fast DDS everywhere, unicast initial peers: the shipped files.
TEST_F(DeployTest, TwoEmulatedHostsGiveTheSameNumbersAsOneHost) {
  const std::string one = Up(kDeployments + "one_host.yaml", "pd", 200);
  const std::string two = Up(kDeployments + "two_hosts_netns.yaml", "pd", 201);
  ExpectSameNumbers(one, two);
}

// Cyclone on the sensor host, Fast DDS on the robot host, multicast discovery.
TEST_F(DeployTest, MixedVendorsWithMulticastDiscoveryGiveTheSameNumbers) {
  const std::string file = DeploymentVariant(
      "two_hosts_netns.yaml", TempDir("mixed"),
      {{"discovery: unicast", "discovery: multicast"},
       {"force_sensor: {host: sensor}", "force_sensor: {host: sensor, vendor: cyclone}"}});
  const std::string one = Up(kDeployments + "one_host.yaml", "tanhd", 202);
  const std::string two = Up(file, "tanhd", 203);
  ExpectSameNumbers(one, two);
}

// Wall clock across routed hosts with 1 ms +- 0.2 ms on the link (deploy/link_relay.py), with
// the periodic streams' deadline set by the deployment (qos_override).
struct DeadlineCase {
  const char* name;
  const char* setting;   // the deployment's wall.periodic deadline
  double deadline_ms;    // what every process must log
  bool misses_expected;  // tighter than the 2.5 ms period: missed every period
};

class DelayedLinkTest : public DeployTest, public ::testing::WithParamInterface<DeadlineCase> {};

TEST_P(DelayedLinkTest, TaskCompletesWrenchLatencyShowsTheDelayDeadlineIsHonoured) {
  const DeadlineCase& c = GetParam();
  const std::string file =
      DeploymentVariant("two_hosts_delay.yaml", TempDir(std::string("delay_") + c.name), {},
                        std::string("qos_override:\n  wall:\n    periodic: {") + c.setting + "}\n");
  const std::string json = Up(file, "pd", c.misses_expected ? 204 : 205);
  ASSERT_FALSE(json.empty()) << last_.out;
  EXPECT_EQ(Numbers(json, "received"), Numbers(json, "expected")) << json;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      last_.out, m,
      std::regex("link_relay: ([0-9]+) packets passed, 0 dropped, delay mean ([0-9.]+)")))
      << last_.out;
  const double mean_ms = std::stod(m[2].str());
  const double wrench_p50_us = Numbers(json, "wrench_latency_p50_us").at(0);
  const double sensor_misses = Numbers(json, "force_sensor_deadline_missed").at(0);
  std::printf(
      "deadline %s, across the delayed link: %s packets, relay hold mean %.3f ms; Wrench "
      "latency (force_sensor -> controller, crosses the link) p50 %.0f us p99 %.0f us; loop "
      "latency JointState -> JointCommand (robot host only) p50 %.0f us p99 %.0f us; deadline "
      "misses: force_sensor %.0f, all %.0f\n",
      c.setting, m[1].str().c_str(), mean_ms, wrench_p50_us,
      Numbers(json, "wrench_latency_p99_us").at(0), Numbers(json, "latency_p50_us").at(0),
      Numbers(json, "latency_p99_us").at(0), sensor_misses, Numbers(json, "deadline_missed").at(0));
  EXPECT_GT(std::stol(m[1].str()), 1000);
  EXPECT_GE(mean_ms, 0.95);  // never early
  EXPECT_LE(mean_ms, 5.0);   // a userspace relay on a loaded 2-vCPU machine adds some
  // Every Wrench crosses the relay, which holds each packet >= delay - jitter = 0.8 ms.
  EXPECT_GE(wrench_p50_us, 800.0) << json;
  // The deployment's deadline reaches every process (logged at start) ...
  char logged[64];
  std::snprintf(logged, sizeof(logged), "periodic deadline %.6f ms", c.deadline_ms);
  for (const char* comp : {"force_sensor", "joint_io", "impedance_controller", "plant"}) {
    EXPECT_NE(ReadFile(run_ + "/pd_" + comp + ".log").find(logged), std::string::npos)
        << comp << " does not log '" << logged << "'";
  }
  // ... and acts: force_sensor's PlantWrench reader and Wrench writer count DDS deadline
  // events only (no own check). 10 s at 400 Hz = 4000 periods: a deadline below the period
  // (2 ms < 2.5 ms; the least Fast DDS can time) is missed at least once per period on each;
  // one of 20 periods (50 ms) only on a 50 ms gap.
  if (c.misses_expected) {
    EXPECT_GE(sensor_misses, 0.9 * 4000) << json;
  } else {
    EXPECT_LE(sensor_misses, 40) << json;  // 1 % of the periods
  }
  EXPECT_TRUE(NoEmulatedHosts()) << Namespaces();
}

INSTANTIATE_TEST_SUITE_P(Deadlines, DelayedLinkTest,
                         ::testing::Values(DeadlineCase{"tight", "deadline_s: 0.002", 2.0, true},
                                           DeadlineCase{"loose", "deadline_periods: 20", 50.0,
                                                        false}),
                         [](const ::testing::TestParamInfo<DeadlineCase>& info) {
                           return std::string(info.param.name);
                         });

TEST_F(DeployTest, DownLeavesNoProcessAndNoNamespace) {
  const std::string run = TempDir("detached");
  const CommandResult up = Execute(ImpDeploy(state_) + " up " + kDeployments +
                                   "two_hosts_netns.yaml --detach --law all --run-dir " + run +
                                   " -- --domain 206 --clock wall");  // 10 s per law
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
  const std::string igmp = Execute("ip netns exec " + Netns("robot") + " cat /proc/net/igmp").out;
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
  const char* base;  // shipped deployment it is made from
  const char* from;
  const char* to;
  const char* message;
};

class DeployValidationTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(DeployValidationTest, FailsBeforeAnythingStarts) {
  const BadCase& c = GetParam();
  const std::string dir = TempDir(std::string("bad_") + c.name);
  const std::string file = DeploymentVariant(c.base, dir, {{c.from, c.to}});
  const bool none_before = NoEmulatedHosts();
  const CommandResult r =
      Execute(ImpDeploy(dir + "/state") + " up " + file + " --run-dir " + dir + "/run");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(file), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(c.message), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nothing was started"), std::string::npos) << r.out;
  EXPECT_EQ(NoEmulatedHosts(), none_before) << Namespaces();
  struct stat st {};
  EXPECT_NE(stat((dir + "/run").c_str(), &st), 0) << "run folder created";
}

INSTANTIATE_TEST_SUITE_P(
    Deployments, DeployValidationTest,
    ::testing::Values(
        BadCase{"unknown_component", "two_hosts_netns.yaml",
                "  trajectory_generator: {host: robot}", "  trajectory_generatr: {host: robot}",
                "components.trajectory_generatr: unknown key"},
        BadCase{"undefined_host", "two_hosts_netns.yaml", "force_sensor: {host: sensor}",
                "force_sensor: {host: sensr}",
                "components.force_sensor.host: host 'sensr' is used but not defined"},
        BadCase{"missing_config", "two_hosts_netns.yaml", "config/paper_experiment.yaml",
                "config/no_such_file.yaml",
                "config: file '" IMP_SOURCE_DIR "/deploy/config/no_such_file.yaml' does not exist"},
        BadCase{"unknown_discovery", "two_hosts_netns.yaml", "discovery: unicast",
                "discovery: gossip", "discovery: 'gossip': expected unicast, multicast or server"},
        // The Fast DDS discovery server drops other vendors' announcements: refused up front.
        BadCase{"server_with_cyclone", "two_hosts_server.yaml", "force_sensor: {host: sensor}",
                "force_sensor: {host: sensor, vendor: cyclone}",
                "components.force_sensor.vendor: 'cyclone' cannot take part in 'discovery: "
                "server'"},
        BadCase{"server_on_undefined_host", "two_hosts_server.yaml", "{host: robot, port",
                "{host: robut, port", "discovery_server.host: host 'robut' is used but not"},
        BadCase{"qos_override_unknown_key", "two_hosts_netns.yaml", "launcher: robot",
                "qos_override: {wall: {periodic: {deadline_ms: 1}}}\nlauncher: robot",
                "qos_override.wall.periodic.deadline_ms: unknown key"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

}  // namespace
