// Deployments for real: deploy/imp_deploy brings the five processes up on emulated hosts
// (network namespaces from deploy/hosts.sh) and the scores must equal the one-host run; wall
// mode across a delayed link (Wrench latency, deadlines set by the deployment); down leaves
// nothing behind; bad deployment files are refused before anything starts.
// Needs root and `ip netns` (skipped otherwise, except the validation tests).

#include <signal.h>

#include <chrono>
#include <thread>

#include "deploy_support.h"
#include "experiment/experiment.h"
#include "support/machine_pause.h"

namespace {

using namespace imp::deploy_test;

// True if the wall run `json` was held for timing after the stall probe measured a pause longer
// than the silence that holds the arm (support/machine_pause.h): then only the hold is judged
// (the tool dropped < 1 cm), not the tracking.
bool HeldAfterAMachinePause(const std::string& json) {
  const imp::SystemConfig config = imp::LoadSystemConfig(IMP_DEFAULT_CONFIG);
  if (!imp::test::HoldExplainedByAMachinePause(json, imp::test::HoldAfter_s(config))) return false;
  EXPECT_LT(Numbers(json, "safe_drop_m").at(0), 0.01) << json;
  return true;
}

// Fast DDS everywhere, unicast initial peers: the shipped files.
TEST_F(DeployTest, TwoEmulatedHostsGiveTheSameNumbersAsOneHost) {
  const std::string one = Up(kDeployments + "one_host.yaml", "pd", 200);
  const std::string two = Up(kDeployments + "two_hosts_netns.yaml", "pd", 201);
  ExpectSameNumbers(one, two);
}

// Cyclone on the sensor host, Fast DDS on the robot host, multicast discovery (security off: the
// two vendors cannot complete the secure handshake, docs/security.md).
TEST_F(DeployTest, MixedVendorsWithMulticastDiscoveryGiveTheSameNumbers) {
  const std::string file = DeploymentVariant(
      "two_hosts_netns.yaml", TempDir("mixed"),
      {{"discovery: unicast", "discovery: multicast\nsecurity: off"},  // mixed: not secure
       {"force_sensor: {host: sensor}", "force_sensor: {host: sensor, vendor: cyclone}"}});
  const std::string one = Up(kDeployments + "one_host.yaml", "tanhd", 202);
  const std::string two = Up(file, "tanhd", 203);
  ExpectSameNumbers(one, two);
}

// The paper's two computers with the real driver path: the sensor host runs imp_netft_emulator
// (a Net F/T box on its own loopback) and force_sensor --device netft, the robot host the rest;
// wall clock, so it must track as the reproduction does within 25 % (as the sim device does).
TEST_F(DeployTest, TwoHostsThroughTheNetFtDriverTrackLikeTheSimDevice) {
  const std::string json = Up(kDeployments + "two_hosts_netft.yaml", "pd", 206);
  ASSERT_FALSE(json.empty()) << last_.out;
  const double lockstep =
      imp::RunExperiment(imp::LoadSystemConfig(IMP_DEFAULT_CONFIG), imp::ParseLaw("pd")).xi_L2_m;
  const double xi = Numbers(json, "xi_L2_m").at(0);
  std::printf(
      "two hosts through netft: xi_L2 %.6f m (reproduction %.6f m), force_sensor "
      "deadline misses %.0f, Wrench latency p50 %.0f us\n",
      xi, lockstep, Numbers(json, "force_sensor_deadline_missed").at(0),
      Numbers(json, "wrench_latency_p50_us").at(0));
  if (!HeldAfterAMachinePause(json)) {
    EXPECT_NEAR(xi, lockstep, 0.25 * lockstep) << json;
  }
  EXPECT_NE(ReadFile(run_ + "/pd_force_sensor.log").find("Net F/T at 127.0.0.1:49152: samples="),
            std::string::npos);
  EXPECT_NE(ReadFile(run_ + "/pd_netft_emulator.log").find("records="), std::string::npos);
  EXPECT_TRUE(NoEmulatedHosts()) << Namespaces();
}

// Both real driver paths: the sensor host as above, and the robot host's joint_io through the
// udp_image plug-in and imp_udp_image_emulator (an I/O box on its loopback serving the plant's
// encoders and amplifiers); it must track as the reproduction does within 25 %, never held
// unless a measured pause of the machine explains the hold.
TEST_F(DeployTest, TwoHostsThroughBothDriversTrackLikeTheSimulatedDevices) {
  const std::string json = Up(kDeployments + "two_hosts_drivers.yaml", "pd", 207);
  ASSERT_FALSE(json.empty()) << last_.out;
  const double lockstep =
      imp::RunExperiment(imp::LoadSystemConfig(IMP_DEFAULT_CONFIG), imp::ParseLaw("pd")).xi_L2_m;
  const double xi = Numbers(json, "xi_L2_m").at(0);
  std::printf("two hosts through netft and udp_image: xi_L2 %.6f m (reproduction %.6f m)\n", xi,
              lockstep);
  if (!HeldAfterAMachinePause(json)) {
    EXPECT_NEAR(xi, lockstep, 0.25 * lockstep) << json;
    EXPECT_EQ(Numbers(json, "joint_io_mode").at(0), 2.0) << json;
  }
  EXPECT_NE(
      ReadFile(run_ + "/pd_joint_io.log").find("UDP process image at 127.0.0.1:34980: frames="),
      std::string::npos);
  EXPECT_NE(ReadFile(run_ + "/pd_udp_image_emulator.log").find("outputs="), std::string::npos);
  EXPECT_NE(ReadFile(run_ + "/pd_netft_emulator.log").find("records="), std::string::npos);
  EXPECT_TRUE(NoEmulatedHosts()) << Namespaces();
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

// The pids (second group of `pattern`) of the lines of `imp_deploy status` output it matches.
std::vector<int> AlivePids(const std::string& status, const std::string& pattern) {
  std::vector<int> pids;
  const std::regex line(pattern);
  for (std::sregex_iterator it(status.begin(), status.end(), line), end; it != end; ++it) {
    pids.push_back(std::stoi((*it)[2].str()));
  }
  return pids;
}

// Every component of the run in folder `run` ended through the stop sequence: each logs its
// "stopped in mode" line (one SIGKILLed by cleanup would not).
void ExpectEveryComponentStoppedInOrder(const std::string& run) {
  for (const char* c :
       {"plant", "force_sensor", "joint_io", "trajectory_generator", "impedance_controller"}) {
    const std::string log = ReadFile(run + "/pd_" + std::string(c) + ".log");
    EXPECT_NE(log.find("stopped in mode"), std::string::npos) << c << ":\n" << log;
  }
}

// SIGKILLs the imp_bridge that `imp_deploy status` (its output `status`) lists, and returns
// imp_run's words for its end, "bridge (pid N) ended during the run" (N = 0: none listed, which
// fails the test with imp_run's log of the run folder `run`).
std::string KillTheBridge(const std::string& status, const std::string& run) {
  const std::vector<int> bridge = AlivePids(status, "(imp_bridge) +pid +([0-9]+) alive");
  EXPECT_EQ(bridge.size(), 1u) << status << ReadFile(run + "/imp_run.log");
  if (bridge.size() == 1) {
    EXPECT_EQ(::kill(bridge[0], SIGKILL), 0);
  }
  return "bridge (pid " + std::to_string(bridge.size() == 1 ? bridge[0] : 0) +
         ") ended during the run";
}

TEST_F(DeployTest, DownLeavesNoProcessAndNoNamespace) {
  const std::string run = TempDir("detached");
  const CommandResult up = Execute(ImpDeploy(state_) + " up " + kDeployments +
                                   "two_hosts_netns.yaml --detach --law all --run-dir " + run +
                                   " -- --domain 206 --clock wall");  // 10 s per law
  ASSERT_EQ(up.status, 0) << up.out;
  const CommandResult status = Execute(ImpDeploy(state_) + " status");
  EXPECT_EQ(status.status, 0) << status.out;
  const std::vector<int> pids =
      AlivePids(status.out, "(\\w+) +pid +([0-9]+) alive mode \\S+");  // any mode (a hold too)
  EXPECT_EQ(pids.size(), 5u) << status.out;
  // What UpFailureTest's leftover check finds while a run is up: supervisor, imp_run, five
  // components (and the `ip netns exec` and /usr/bin/env wrappers until they exec).
  EXPECT_GE(OwnProcesses().size(), 7u) << CommandLines(OwnProcesses());
  // Unicast discovery: no multicast group joined on the robot host (224.0.0.1 is the kernel's).
  const std::string igmp = Execute("ip netns exec " + Netns("robot") + " cat /proc/net/igmp").out;
  EXPECT_EQ(std::regex_search(igmp, std::regex("\\t\\t\\t\\t(?!010000E0)[0-9A-F]{8}")), false)
      << igmp;

  const CommandResult down = Execute(ImpDeploy(state_) + " down");
  EXPECT_EQ(down.status, 0) << down.out;
  EXPECT_NE(down.out.find("processes left: 0"), std::string::npos) << down.out;
  for (int pid : pids) EXPECT_FALSE(Alive(pid)) << "pid " << pid;
  EXPECT_TRUE(NoEmulatedHosts()) << Namespaces();
  EXPECT_EQ(OwnProcesses(), std::vector<int>{}) << CommandLines(OwnProcesses());
  EXPECT_EQ(Execute(ImpDeploy(state_) + " status").status, 3);
  EXPECT_EQ(Execute("ls /dev/shm | grep -ci fastrtps").out, "0\n");
}

// The supervisor killed by SIGKILL mid-run on two emulated hosts: no orphan. imp_run gets
// SIGTERM on its supervisor's death (PR_SET_PDEATHSIG) and stops the five components in the stop
// order (joint_io first: the arm is held before the rest goes); all are gone within the bound.
TEST_F(DeployTest, AKilledSupervisorLeavesNoProcessRunning) {
  const std::string run = TempDir("supervisor_killed");
  const CommandResult up = Execute(ImpDeploy(state_) + " up " + kDeployments +
                                   "two_hosts_netns.yaml --detach --law pd --run-dir " + run +
                                   " -- --domain 219 --clock wall");
  ASSERT_EQ(up.status, 0) << up.out;
  const CommandResult status = Execute(ImpDeploy(state_) + " status");
  const std::vector<int> supervisor = AlivePids(status.out, "(supervisor) pid ([0-9]+) alive");
  ASSERT_EQ(supervisor.size(), 1u) << status.out;
  // Alive in any mode: a host pause may have put joint_io in its hold already (seen in CI:
  // 9-35 deadline misses at once), which changes nothing of what a killed supervisor leaves.
  const std::vector<int> pids = AlivePids(status.out, "(\\w+) +pid +([0-9]+) alive mode \\S+");
  ASSERT_EQ(pids.size(), 5u) << status.out;
  ASSERT_EQ(::kill(supervisor[0], SIGKILL), 0);
  constexpr double kBound_s = 15.0;  // imp_run's stop sequence, each process's DDS teardown
  const auto killed = std::chrono::steady_clock::now();
  while (!OwnProcesses().empty() &&
         std::chrono::steady_clock::now() - killed < std::chrono::duration<double>(kBound_s)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // poll /proc at 20 Hz
  }
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  std::printf("supervisor killed: every process gone after %.1f s\n", took);
  EXPECT_EQ(OwnProcesses(), std::vector<int>{}) << CommandLines(OwnProcesses());
  const std::string joint_io = ReadFile(run + "/pd_joint_io.log");
  EXPECT_NE(joint_io.find("stopped in mode"), std::string::npos) << joint_io;
  EXPECT_EQ(Execute(ImpDeploy(state_) + " down").status, 0);  // the namespaces, the state file
  EXPECT_TRUE(NoEmulatedHosts()) << Namespaces();
}

// The same with the discovery server and Cyclone components: the server and imp_bridge go too.
TEST_F(DeployTest, DownAlsoStopsTheDiscoveryServerAndTheBridge) {
  const std::string run = TempDir("detached_server");
  const std::string file = DeploymentVariant(
      "two_hosts_server.yaml", run,
      {{"force_sensor: {host: sensor}", "force_sensor: {host: sensor, vendor: cyclone}"}});
  const CommandResult up =
      Execute(ImpDeploy(state_) + " up " + file + " --detach --law all --run-dir " + run +
              " -- --domain 215 --clock wall");  // 10 s per law
  ASSERT_EQ(up.status, 0) << up.out;
  const CommandResult status = Execute(ImpDeploy(state_) + " status");
  EXPECT_EQ(status.status, 0) << status.out;
  const std::vector<int> pids = AlivePids(status.out, "(\\w+) +pid +([0-9]+) alive");
  EXPECT_EQ(pids.size(), 8u) << status.out;  // supervisor, five components, server, bridge
  EXPECT_NE(status.out.find("imp_bridge"), std::string::npos) << status.out;

  const CommandResult down = Execute(ImpDeploy(state_) + " down");
  EXPECT_EQ(down.status, 0) << down.out;
  for (int pid : pids) EXPECT_FALSE(Alive(pid)) << "pid " << pid;
  EXPECT_TRUE(NoEmulatedHosts()) << Namespaces();
  EXPECT_EQ(Execute("ls /dev/shm | grep -ci fastrtps").out, "0\n");
}

// imp_bridge killed by SIGKILL mid-run (discovery server, a Cyclone force sensor behind the
// bridge, wall mode): an observer for imp_run (imp_deploy passes --observe bridge=PID). The run
// goes on to its end — the controller holds on the stale Wrench it no longer gets — and its stop
// order; the bridge's end is in the log, the JSON ("bridge_failure") and Diagnostics, and the
// deployment exits 1.
TEST_F(DeployTest, AKilledBridgeIsReportedAndTheRunGoesOnToItsEnd) {
  const std::string run = TempDir("bridge_killed");
  const std::string file = DeploymentVariant(
      "two_hosts_server.yaml", run,
      {{"force_sensor: {host: sensor}", "force_sensor: {host: sensor, vendor: cyclone}"}});
  CommandResult up;
  std::thread deployment([&] {
    up = Execute(ImpDeploy(state_) + " up " + file + " --law pd --run-dir " + run +
                 " -- --domain 73 --clock wall --timeout 120");
  });
  WaitUntilRunning(run);
  const std::vector<int> bridge =
      AlivePids(Execute(ImpDeploy(state_) + " status").out, "(imp_bridge) +pid +([0-9]+) alive");
  EXPECT_EQ(bridge.size(), 1u) << ReadFile(run + "/imp_run.log");
  if (bridge.size() == 1) {
    std::this_thread::sleep_for(std::chrono::seconds(1));  // into the task
    EXPECT_EQ(::kill(bridge[0], SIGKILL), 0);
  }
  deployment.join();
  EXPECT_EQ(up.status, 1) << up.out;
  const std::string how =
      "bridge (pid " + std::to_string(bridge.empty() ? 0 : bridge[0]) + ") ended during the run";
  EXPECT_NE(up.out.find("imp_run: " + how), std::string::npos) << up.out;
  EXPECT_NE(up.out.find("the control run goes on without the bridge"), std::string::npos) << up.out;
  const std::string j = JsonLine(up.out);
  ASSERT_FALSE(j.empty()) << up.out;
  const imp::Json run_json = imp::test::ParseJson(j);
  EXPECT_EQ(run_json["received"], run_json["expected"]) << j;
  EXPECT_NE(run_json.value("bridge_failure", "").find(how), std::string::npos) << j;
  EXPECT_NE(
      run_json.value("observers_in_diagnostics", imp::Json::object()).value("bridge", "").find(how),
      std::string::npos)
      << j;
  EXPECT_EQ(run_json.value("controller_mode", -1), 3) << j;  // held: no Wrench after the kill
  ExpectEveryComponentStoppedInOrder(run);
}

// imp_bridge killed by SIGKILL mid-run in lockstep (the server_mixed_vendors layout: plant and
// force sensor on Cyclone, behind the bridge): their steps come only through it, so simulated
// time stands still. imp_run stops the run at once in the stop order instead of waiting for its
// --timeout (120 s here): the bridge is named on stderr, in the JSON (`bridge_failure`,
// `stopped_early`, fewer states than the task's) and in Diagnostics; exit 1.
TEST_F(DeployTest, AKilledBridgeInLockstepStopsTheRunAtOnce) {
  const std::string run = TempDir("bridge_killed_lockstep");
  const std::string file = DeploymentVariant(
      "two_hosts_server.yaml", run,
      {{"force_sensor: {host: sensor}", "force_sensor: {host: sensor, vendor: cyclone}"},
       {"plant: {host: robot}", "plant: {host: robot, vendor: cyclone}"}});
  CommandResult up;
  std::chrono::steady_clock::time_point ended;
  std::thread deployment([&] {
    up = Execute(ImpDeploy(state_) + " up " + file + " --law pd --run-dir " + run +
                 " -- --domain 75 --clock lockstep --timeout 120");
    ended = std::chrono::steady_clock::now();
  });
  WaitUntilRunning(run);
  const std::string status = Execute(ImpDeploy(state_) + " status").out;
  const auto killed = std::chrono::steady_clock::now();
  const std::string how = KillTheBridge(status, run);
  deployment.join();
  const double took = std::chrono::duration<double>(ended - killed).count();
  std::printf("bridge killed in lockstep: imp_deploy up ended %.1f s later\n", took);
  constexpr double kBound_s = 45.0;  // the stop sequence (DDS teardowns), far below --timeout
  EXPECT_LT(took, kBound_s) << up.out;
  EXPECT_EQ(up.status, 1) << up.out;
  EXPECT_NE(up.out.find("imp_run: " + how), std::string::npos) << up.out;
  EXPECT_NE(up.out.find("the control run cannot go on without the bridge"), std::string::npos)
      << up.out;
  EXPECT_NE(up.out.find("the lockstep run cannot advance without the bridge (plant, "
                        "force_sensor behind it)"),
            std::string::npos)
      << up.out;
  EXPECT_EQ(up.out.find("timed out"), std::string::npos) << up.out;
  const std::string j = JsonLine(up.out);
  ASSERT_FALSE(j.empty()) << up.out;
  const imp::Json run_json = imp::test::ParseJson(j);
  EXPECT_LT(run_json.value("received", 0), run_json.value("expected", 0)) << j;
  EXPECT_NE(run_json.value("stopped_early", "").find("cannot advance without the bridge"),
            std::string::npos)
      << j;
  EXPECT_NE(run_json.value("bridge_failure", "").find(how), std::string::npos) << j;
  EXPECT_NE(
      run_json.value("observers_in_diagnostics", imp::Json::object()).value("bridge", "").find(how),
      std::string::npos)
      << j;
  ExpectEveryComponentStoppedInOrder(run);
  // The plant stood still from the bridge's end: stepped only by the torques that answered the
  // states imp_run received (at most one more in flight), no stale one after them.
  const std::string plant = ReadFile(run + "/pd_plant.log");
  std::smatch cycles;
  ASSERT_TRUE(std::regex_search(plant, cycles, std::regex("stopped in mode \\w+: cycles=([0-9]+)")))
      << plant;
  EXPECT_LE(std::stol(cycles[1].str()), run_json.value("received", 0) + 1) << plant;
}

// imp_bridge killed by SIGKILL mid-run in wall mode, the plant behind it (the server_mixed_vendors
// layout, a 2 s task): joint_io no longer gets encoder samples nor reaches the amplifiers. It
// holds on the lost encoder stream (docs/safety.md: 8 periods without a new sample, + one for the
// fault's instant and one for the last sample's: 10 periods of the bridge's end, the newest ground
// truth that came through it), the controller holds on the missing JointStates, the run ends by
// its clock and stops in the stop order, the bridge is named, exit 1, no process left.
TEST_F(DeployTest, AKilledBridgeInWallModeIsHeldByJointIo) {
  const std::string run = TempDir("bridge_killed_wall");
  const std::string shipped = kSource + "/deploy/config/paper_experiment.yaml";
  std::ofstream(run + "/short.yaml") << std::regex_replace(
      ReadFile(shipped), std::regex("duration_s: *[0-9.]+"), "duration_s: 2.0");
  std::ofstream(run + "/qos.yaml") << ReadFile(kSource + "/deploy/config/qos.yaml");  // beside it
  const std::string file = DeploymentVariant(
      "two_hosts_server.yaml", run,
      {{"config: " + shipped, "config: " + run + "/short.yaml"},
       {"force_sensor: {host: sensor}", "force_sensor: {host: sensor, vendor: cyclone}"},
       {"plant: {host: robot}", "plant: {host: robot, vendor: cyclone}"}});
  CommandResult up;
  std::chrono::steady_clock::time_point ended;
  std::thread deployment([&] {
    up = Execute(ImpDeploy(state_) + " up " + file + " --law pd --run-dir " + run +
                 " -- --domain 76 --clock wall --timeout 60");
    ended = std::chrono::steady_clock::now();
  });
  // joint_io applies the controller's torques (mode running) before the bridge goes.
  const bool running = imp::test::WaitUntil(
      [&] {
        const imp::Json s = imp::test::ParseJson(ReadFile(run + "/status.json"));
        const imp::Json none = imp::Json::object();
        return s.is_object() && s.value("phase", "") == "running" &&
               s.value("processes", none).value("joint_io", none).value("mode", "") == "running";
      },
      std::chrono::seconds(90));
  EXPECT_TRUE(running) << ReadFile(run + "/imp_run.log");
  const std::string status = Execute(ImpDeploy(state_) + " status").out;
  const auto killed = std::chrono::steady_clock::now();
  const std::string how = KillTheBridge(status, run);
  deployment.join();
  const double took = std::chrono::duration<double>(ended - killed).count();
  EXPECT_EQ(up.status, 1) << up.out;
  EXPECT_NE(up.out.find("imp_run: " + how), std::string::npos) << up.out;
  EXPECT_EQ(up.out.find("did not stop within"), std::string::npos) << up.out;  // no SIGKILL
  const std::string j = JsonLine(up.out);
  ASSERT_FALSE(j.empty()) << up.out;
  const imp::Json run_json = imp::test::ParseJson(j);
  EXPECT_NE(run_json.value("bridge_failure", "").find(how), std::string::npos) << j;
  EXPECT_LT(run_json.value("received", 0), run_json.value("expected", 0)) << j;
  // Held by joint_io on the lost encoder stream, within its bound of the bridge's end.
  EXPECT_EQ(run_json.value("safe_by", ""), "joint_io") << j;
  EXPECT_EQ(run_json.value("joint_io_mode", -1), 3) << j;
  EXPECT_NE(run_json.value("joint_io_reason", "").find("encoder stream lost"), std::string::npos)
      << j;
  const double held_after_s = run_json.value("fault_safe_after_s", -1.0);
  std::printf(
      "bridge killed in wall mode: joint_io held %.1f ms after its end (%s), %d of %d "
      "states, imp_deploy up ended %.1f s after the kill\n",
      1e3 * held_after_s, run_json.value("joint_io_reason", "").c_str(),
      run_json.value("received", 0), run_json.value("expected", 0), took);
  constexpr double kH = 0.0025;  // timing.h_s of the shipped configuration
  EXPECT_GE(held_after_s, 0.0) << j;
  EXPECT_LE(held_after_s, 10 * kH) << j;
  // The controller stops acting on frozen positions: JointState missing within its own 13
  // periods of joint_io's bound.
  EXPECT_EQ(run_json.value("controller_mode", -1), 3) << j;
  const std::string controller = run_json.value("controller_reason", "");
  std::smatch held;
  ASSERT_TRUE(std::regex_search(controller, held,
                                std::regex("safe stop at t=([0-9.]+) s: JointState missing")))
      << j;
  const double controller_after_s = std::stod(held[1].str()) - run_json.value("fault_at_s", 0.0);
  std::printf("the controller held %.1f ms after the bridge's end\n", 1e3 * controller_after_s);
  EXPECT_LE(controller_after_s, (10 + 13) * kH) << j;
  // Ground truth behind the dead bridge (its Diagnostics cannot come through): the amplifiers,
  // no longer commanded, braked on their watchdog.
  const std::string plant = ReadFile(run + "/pd_plant.log");
  std::smatch brake;
  EXPECT_TRUE(std::regex_search(
      plant, brake, std::regex("safe stop at t=([0-9.]+) s: amplifier command watchdog")))
      << plant;
  if (!brake.empty()) {
    std::printf("the plant's amplifiers braked %.1f ms after the bridge's end (plant time)\n",
                1e3 * (std::stod(brake[1].str()) - run_json.value("fault_at_s", 0.0)));
  }
  // Stopped by the stop sequence (each logs its end), nothing left running.
  ExpectEveryComponentStoppedInOrder(run);
  EXPECT_EQ(OwnProcesses(), std::vector<int>{}) << CommandLines(OwnProcesses());
}

// A failure at any step of `up` (IMP_DEPLOY_FAIL_AFTER=STEP, deploy/resources.py) undoes exactly
// what was made: exit 1, and no process of this test, emulated host, Fast DDS shared-memory file
// or state record is left. `made` is what the output shows the step had made before it failed.
struct FailureCase {
  const char* step;
  const char* shipped;  // deployment; with the discovery server a Cyclone force sensor (imp_bridge)
  const char* made;
  int domain;
};

class UpFailureTest : public DeployTest, public ::testing::WithParamInterface<FailureCase> {};

TEST_P(UpFailureTest, UndoesEverythingItMade) {
  const FailureCase& c = GetParam();
  const std::string dir = TempDir(std::string("failure_") + c.step);
  std::vector<std::pair<std::string, std::string>> edits;
  if (std::string(c.shipped) == "two_hosts_server.yaml") {
    edits = {{"force_sensor: {host: sensor}", "force_sensor: {host: sensor, vendor: cyclone}"}};
  }
  const std::string file = DeploymentVariant(c.shipped, dir, edits);
  const CommandResult r = Execute("IMP_DEPLOY_FAIL_AFTER=" + std::string(c.step) + " " +
                                  ImpDeploy(state_) + " up " + file + " --law pd --run-dir " + dir +
                                  "/run -- --domain " + std::to_string(c.domain) + " --timeout 60");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("failure injected after step '" + std::string(c.step) + "'"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(c.made), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("everything it had started is stopped and removed again"), std::string::npos)
      << r.out;
  EXPECT_EQ(OwnProcesses(), std::vector<int>{}) << CommandLines(OwnProcesses());
  EXPECT_TRUE(NoEmulatedHosts()) << Namespaces();
  EXPECT_EQ(Execute("ls /dev/shm | grep -ci fastrtps").out, "0\n");
  EXPECT_EQ(Execute(ImpDeploy(state_) + " status").status, 3);  // no state record
}

INSTANTIATE_TEST_SUITE_P(
    Steps, UpFailureTest,
    ::testing::Values(
        FailureCase{"hosts", "two_hosts_netns.yaml", "imp_deploy: emulated hosts robot", 220},
        // The relay's final line is written when it is stopped.
        FailureCase{"relay", "two_hosts_delay.yaml", "packets passed", 221},
        FailureCase{"server", "two_hosts_server.yaml", "imp_deploy: discovery server on", 222},
        FailureCase{"bridge", "two_hosts_server.yaml", "imp_deploy: imp_bridge up for", 223},
        FailureCase{"imp_run", "two_hosts_server.yaml", "imp_deploy: imp_bridge up for", 224},
        // Everything up: relay, both hosts, imp_run and its five components ready.
        FailureCase{"ready", "two_hosts_delay.yaml", "packets passed", 225},
        FailureCase{"ready", "two_hosts_server.yaml", "imp_deploy: imp_bridge up for", 226}),
    [](const ::testing::TestParamInfo<FailureCase>& info) {
      return std::string(info.param.step) + "_" + std::to_string(info.param.domain);
    });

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
        // imp_run joins as a discovery-server client, which only Fast DDS has (Cyclone
        // components are bridged; see DiscoveryModeTest).
        BadCase{"server_with_cyclone_launcher", "two_hosts_server.yaml", "discovery: server",
                "discovery: server\nvendor: cyclone",
                "vendor: 'cyclone' cannot be imp_run's vendor in 'discovery: server'"},
        // Fast DDS 2.9's discovery server has no DDS Security (docs/security.md).
        BadCase{"secure_server", "two_hosts_server.yaml", "security: off", "security: on",
                "security: a secure run cannot use 'discovery: server': Fast DDS 2.9's"},
        BadCase{"server_on_undefined_host", "two_hosts_server.yaml", "{host: robot, port",
                "{host: robut, port", "discovery_server.host: host 'robut' is used but not"},
        BadCase{"qos_override_unknown_key", "two_hosts_netns.yaml", "launcher: robot",
                "qos_override: {wall: {periodic: {deadline_ms: 1}}}\nlauncher: robot",
                "qos_override.wall.periodic.deadline_ms: unknown key"}),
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
  const std::string j =
      Run("two_hosts_netns.yaml", "", 186,
          "--at '1.5:ip -n " + Netns("sw") + " link set p-sensor down' " + "--at '2.0:ip -n " +
              Netns("sw") + " link set p-sensor up' --rearm 3.0 --record " + TempDir("linkcut") +
              "/run.mcap --record-compression lz4",
          &out);
  ASSERT_FALSE(j.empty()) << out;
  std::printf(
      "link cut at t = %.3f s (+%.1f ms for ip): held by %s %.1f ms later, drop %.2f mm, |tau| "
      "max %.1f / %.1f N·m; re-armed at %.3f s, max |xi| 1.5 s after %.2f mm\n",
      Number(j, "fault_at_s"), 1e3 * Number(j, "fault_window_s"),
      imp::test::JsonText(j, "safe_by").c_str(), 1e3 * Number(j, "fault_safe_after_s"),
      1e3 * Number(j, "fault_drop_m"), Number(j, "fault_tau_max_Nm", 0),
      Number(j, "fault_tau_max_Nm", 1), Number(j, "rearm_at_s"),
      1e3 * Number(j, "xi_max_after_rearm_m"));
  EXPECT_EQ(imp::test::JsonText(j, "safe_by"), "impedance_controller") << j;
  EXPECT_GE(Number(j, "fault_safe_after_s"), 0.0) << j;
  // The link goes down somewhere while `ip` runs (fault_window_s, tens of ms here).
  EXPECT_LE(Number(j, "fault_safe_after_s"), 12 * kH + Number(j, "fault_window_s")) << j;
  EXPECT_LT(Number(j, "fault_drop_m"), 0.01) << j;
  EXPECT_LE(Number(j, "fault_tau_max_Nm", 0), 150.0);
  EXPECT_LE(Number(j, "fault_tau_max_Nm", 1), 15.0);
  // Restored 0.5 s after the cut, still held 1 s later when the re-arm is sent.
  EXPECT_EQ(Number(j, "controller_mode_before_rearm"), 3.0) << j;
  // A pause of the whole machine far beyond the loop's slack (seen in CI: 50-53 ms, joint_io then
  // rightly held again on missed commands) leaves the tracking after the re-arm unjudged, as in
  // the host-pause tests (docs/qos.md): the test says so instead of failing.
  if (Number(j, "host_late_max_us") > 20'000) {
    std::printf("the machine paused %.1f ms: the tracking after the re-arm is not judged\n",
                1e-3 * Number(j, "host_late_max_us"));
  } else {
    EXPECT_EQ(Number(j, "controller_mode"), 2.0) << j;
    EXPECT_NE(imp::test::JsonText(j, "controller_reason").find("re-armed at t="), std::string::npos)
        << j;
    EXPECT_EQ(Number(j, "joint_io_mode"), 2.0) << j;
    EXPECT_GT(Number(j, "xi_max_after_rearm_m"), 0.0) << j;
    EXPECT_LT(Number(j, "xi_max_after_rearm_m"), 0.01) << j;
  }
  EXPECT_EQ(Numbers(j, "received"), Numbers(j, "expected")) << j;
  // The recorder runs beside imp_run on the robot host: everything up to the cut reached it.
  EXPECT_GE(Number(j, "recording_streams_before_fault"), 5.0) << j;
  EXPECT_GT(Number(j, "recording_states_before_fault"), 0.0) << j;
  EXPECT_EQ(Number(j, "recording_gaps_before_fault"), 0.0) << out;
}

// What a lossy or slow link may do: go on with its effects counted and ‖ξ‖L2 within
// `xi_tolerance` (relative) of lockstep's, or end in the controller's safe hold for a stale input
// (or joint_io's for missed commands, or any timing hold after a measured machine pause) with
// the arm held; never a torque beyond Table 1. Returns true if it held.
bool ExpectRunningOrHeld(const std::string& j, double xi_tolerance) {
  const double lockstep =
      imp::RunExperiment(imp::LoadSystemConfig(IMP_DEFAULT_CONFIG), imp::ParseLaw("pd")).xi_L2_m;
  const std::vector<double> tau = Numbers(j, "truth_tau_max_Nm");
  EXPECT_EQ(tau.size(), 2u) << j;
  if (tau.size() == 2) {
    EXPECT_LE(tau[0], 150.0);
    EXPECT_LE(tau[1], 15.0);
  }
  const imp::Json parsed = imp::test::ParseJson(j);
  if (parsed.is_object() && parsed.contains("safe_by") && parsed["safe_by"] == "") {  // nobody held
    EXPECT_EQ(Numbers(j, "controller_mode"), std::vector<double>{2.0}) << j;
    EXPECT_EQ(Numbers(j, "joint_io_mode"), std::vector<double>{2.0}) << j;
    const std::vector<double> xi = Numbers(j, "xi_L2_m");
    EXPECT_FALSE(xi.empty()) << j;
    if (!xi.empty()) {
      EXPECT_NEAR(xi[0], lockstep, xi_tolerance * lockstep) << j;
    }
    return false;
  }
  // A hold that a measured pause of the machine explains is judged as a hold, whatever its
  // timing reason (seen: a 29.8 ms pause outlasted the controller's 25 ms liveliness lease).
  if (HeldAfterAMachinePause(j)) return true;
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
// is a stale input), so a safe hold for that reason is accepted too. Running, ‖ξ‖L2 stays within
// 25 % of lockstep's: seen 5.64–5.73 mm (lockstep 5.685). It was up to 3× and 1.6 m before the
// force sensor stopped waiting for the run command (lost on this link and repaired by Fast DDS's
// 3 s heartbeat, the controller had no force for 3 s while the task went on).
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
  const bool held = ExpectRunningOrHeld(j, 0.25);
  std::printf(
      "20%% loss: %.0f packets passed, %.0f dropped (%.1f %%); controller deadline misses "
      "%.0f, xi_L2 %.3f mm, %s: %s\n",
      passed, dropped, 100 * dropped / (passed + dropped),
      Number(j, "impedance_controller_deadline_missed"), 1e3 * Number(j, "xi_L2_m"),
      held ? "held" : "ran", imp::test::JsonText(j, "controller_reason").c_str());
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
  const bool held = ExpectRunningOrHeld(j, 0.25);
  std::printf("10 ms delay: controller deadline misses %.0f, xi_L2 %.3f mm, f_max %.1f N, %s: %s\n",
              Number(j, "impedance_controller_deadline_missed"), 1e3 * Number(j, "xi_L2_m"),
              Number(j, "f_max_N"), held ? "held" : "ran",
              imp::test::JsonText(j, "controller_reason").c_str());
}

}  // namespace
