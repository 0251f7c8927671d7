// Deployments and the network: discovery in its three modes (unicast peers, multicast, the Fast
// DDS discovery server) gives the one-host (in-process) numbers on two emulated hosts, and a packet
// capture on the robot host's link shows multicast DDS traffic exactly when multicast is on;
// a host reached over ssh (an sshd inside an emulated host, throw-away keys) runs its component
// like any other. Needs root, `ip netns`, tcpdump and sshd (skipped otherwise).

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <thread>

#include "deploy_support.h"

namespace {

using namespace imp::deploy_test;

// A program running in the background with stdout and stderr in `log`; SIGTERM on Stop.
class Background {
 public:
  Background(const std::vector<std::string>& argv, const std::string& log) : log_(log) {
    pid_ = fork();
    if (pid_ == 0) {
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 1);
      dup2(fd, 2);
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  ~Background() { Stop(); }
  Background(const Background&) = delete;
  Background& operator=(const Background&) = delete;

  // Waits until the log contains `text` (or the program ended); true if it does.
  bool WaitForLog(const std::string& text, std::chrono::seconds timeout) const {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      if (ReadFile(log_).find(text) != std::string::npos) return true;
      if (waitpid(pid_, nullptr, WNOHANG) != 0) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polls the condition
    }
    return false;
  }
  void Stop() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  std::string log_;
  pid_t pid_ = -1;
};

bool Installed(const std::string& program) { return access(program.c_str(), X_OK) == 0; }

// Packets in a capture file that match a tcpdump filter.
long CountPackets(const std::string& pcap, const std::string& filter) {
  // One line per packet on stdout ("... IP 10.77.0.2.7411 > ..."); stderr is tcpdump's banner.
  const CommandResult r =
      Execute("tcpdump -n -r '" + pcap + "' '" + filter + "' 2>/dev/null | grep -c ' IP'");
  return std::atol(r.out.c_str());
}

struct DiscoveryCase {
  const char* name;
  const char* base;  // shipped deployment
  const char* from;  // edit that selects the mode
  const char* to;
  bool multicast;  // multicast DDS traffic expected on the link
  bool server;     // discovery through the server's port 11811
  int domain;
  const char* from2 = nullptr;  // a second edit (e.g. a component's vendor)
  const char* to2 = nullptr;
  bool bridged = false;  // Cyclone components reach the server's clients through imp_bridge
};

class DiscoveryModeTest : public DeployTest, public ::testing::WithParamInterface<DiscoveryCase> {};

TEST_P(DiscoveryModeTest, SameNumbersAsOneHostAndMulticastOnlyWhenEnabled) {
  const DiscoveryCase& c = GetParam();
  if (!Installed("/usr/bin/tcpdump")) GTEST_SKIP() << "tcpdump is not installed";
  const std::string dir = TempDir(std::string("discovery_") + c.name);
  std::vector<std::pair<std::string, std::string>> edits = {{c.from, c.to}};
  if (c.from2 != nullptr) edits.emplace_back(c.from2, c.to2);
  const std::string file = DeploymentVariant(c.base, dir, edits);
  const std::string one = InProcess("pd");
  // The hosts exist before `up` (which keeps them) so that the capture sees discovery from the
  // first packet; the robot host's port on the switch carries all its traffic.
  ASSERT_EQ(Execute(kSource + "/deploy/hosts.sh create robot=10.77.0.2 sensor=10.77.0.3").status,
            0);
  const std::string pcap = dir + "/robot.pcap";
  Background capture({"/usr/sbin/ip", "netns", "exec", Netns("sw"), "/usr/bin/tcpdump", "-i",
                      "p-robot", "-n", "-U", "-Z", "root", "-w", pcap, "udp"},
                     dir + "/tcpdump.log");
  ASSERT_TRUE(capture.WaitForLog("listening on", std::chrono::seconds(10)))
      << ReadFile(dir + "/tcpdump.log");
  const std::string shm_before = Execute("ls /dev/shm | grep -i fastrtps").out;
  const std::string two = Up(file, "pd", c.domain + 1);
  capture.Stop();
  ExpectSameNumbers(one, two);
  // Nothing in shared memory (the server too runs on UDP only; see deployment.SERVER_XML).
  EXPECT_EQ(Execute("ls /dev/shm | grep -i fastrtps").out, shm_before);

  const long all = CountPackets(pcap, "udp");
  const long multicast = CountPackets(pcap, "udp and (ip multicast or ip6 multicast)");
  const long server = CountPackets(pcap, "udp port 11811");
  std::printf(
      "discovery %s: %ld UDP packets on the robot host's link, %ld multicast, %ld to or "
      "from the discovery server port\n",
      c.name, all, multicast, server);
  EXPECT_GT(all, 1000) << "the capture missed the run";
  if (c.multicast) {
    EXPECT_GT(CountPackets(pcap, "udp and dst host 239.255.0.1"), 0);
  } else {
    EXPECT_EQ(multicast, 0);
  }
  if (c.server) {
    EXPECT_GT(server, 0);
    EXPECT_NE(ReadFile(run_ + "/resolved.yaml").find("--discovery-server"), std::string::npos);
  } else {
    EXPECT_EQ(server, 0);
  }
  if (c.bridged) {
    // The robot host's components are the server's clients (on that host, so off this link);
    // the Cyclone force sensor, alone on the sensor host, discovers by unicast peers, and its
    // Wrench crossed from Cyclone to the Fast DDS clients through imp_bridge.
    const std::string plan = ReadFile(run_ + "/launch.tsv");
    EXPECT_TRUE(std::regex_search(plan, std::regex("joint_io\t[^\n]*--discovery-server"))) << plan;
    EXPECT_TRUE(std::regex_search(plan, std::regex("force_sensor\t[^\n]*--peer\t10.77.0.2")))
        << plan;
    EXPECT_FALSE(std::regex_search(plan, std::regex("force_sensor\t[^\n]*--discovery-server")))
        << plan;
    const std::string log = ReadFile(run_ + "/imp_bridge.log");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, std::regex("imp/wrench +([0-9]+) +([0-9]+) +([0-9]+)")))
        << log;
    std::printf("imp_bridge: imp/wrench %s A->B, %s B->A, %s refused\n", m[1].str().c_str(),
                m[2].str().c_str(), m[3].str().c_str());
    EXPECT_GT(std::stol(m[2].str()), 1000);  // every lockstep step's Wrench
    EXPECT_EQ(m[3].str(), "0");
  }
}

INSTANTIATE_TEST_SUITE_P(
    Modes, DiscoveryModeTest,
    ::testing::Values(DiscoveryCase{"unicast", "two_hosts_netns.yaml", "discovery: unicast",
                                    "discovery: unicast", false, false, 207},
                      DiscoveryCase{"multicast", "two_hosts_netns.yaml", "discovery: unicast",
                                    "discovery: multicast", true, false, 209},
                      DiscoveryCase{"server", "two_hosts_server.yaml", "discovery: server",
                                    "discovery: server", false, true, 211},
                      // Force sensor (on its own host) and plant on Cyclone: the server admits
                      // only Fast DDS clients, so imp_bridge joins the two vendors.
                      DiscoveryCase{"server_mixed_vendors", "two_hosts_server.yaml",
                                    "force_sensor: {host: sensor}",
                                    "force_sensor: {host: sensor, vendor: cyclone}", false, false,
                                    213, "plant: {host: robot}",
                                    "plant: {host: robot, vendor: cyclone}", true}),
    [](const ::testing::TestParamInfo<DiscoveryCase>& info) {
      return std::string(info.param.name);
    });

// The discovery-server deployment starts every time (issue 17: a start once timed out "waiting
// for every process to match its peers"): 20 starts in a row of a 0.25 s lockstep task on the
// emulated hosts, each matching, running and stopping (about 5 s each).
TEST_F(DeployTest, DiscoveryServerDeploymentStartsTwentyTimesInARow) {
  const std::string dir = TempDir("server_starts");
  const std::string shipped = kSource + "/deploy/config/paper_experiment.yaml";
  std::ofstream(dir + "/short.yaml") << std::regex_replace(
      ReadFile(shipped), std::regex("duration_s: *[0-9.]+"), "duration_s: 0.25");
  std::ofstream(dir + "/qos.yaml") << ReadFile(kSource + "/deploy/config/qos.yaml");  // beside it
  const std::string file = DeploymentVariant(
      "two_hosts_server.yaml", dir, {{"config: " + shipped, "config: " + dir + "/short.yaml"}});
  int failed = 0;
  for (int start = 1; start <= 20; ++start) {
    const std::string json = Up(file, "pd", 89);
    if (json.empty() || last_.status != 0) {
      ++failed;
      ADD_FAILURE() << "start " << start << " of 20 failed:\n" << last_.out;
    }
  }
  std::printf("discovery server: %d of 20 starts failed\n", failed);
  EXPECT_EQ(failed, 0);
}

// The sensor host reached over ssh: sshd in the emulated host, keys made for this test only.
class SshDeployTest : public DeployTest {
 protected:
  // Creates the sensor host, starts sshd in it and writes the deployment that reaches it over
  // ssh, with the further `edits`, into file_ (skips without openssh).
  void StartSshSensor(const std::string& tag,
                      const std::vector<std::pair<std::string, std::string>>& edits = {}) {
    if (!Installed("/usr/sbin/sshd") || !Installed("/usr/bin/ssh-keygen")) {
      GTEST_SKIP() << "openssh-server / openssh-client are not installed";
    }
    dir_ = TempDir(tag);
    ASSERT_EQ(
        Execute("ssh-keygen -q -t ed25519 -N '' -f " + dir_ +
                "/client_key && ssh-keygen -q -t ed25519 -N '' -f " + dir_ + "/host_key && cp " +
                dir_ + "/client_key.pub " + dir_ + "/authorized_keys && mkdir -p /run/sshd")
            .status,
        0);
    std::ofstream(dir_ + "/ssh_config") << "Host sensorbox\n  HostName 10.77.0.3\n  User root\n"
                                        << "  IdentityFile " << dir_ << "/client_key\n"
                                        << "  IdentitiesOnly yes\n  UserKnownHostsFile " << dir_
                                        << "/known_hosts\n  StrictHostKeyChecking no\n";
    ASSERT_EQ(Execute(kSource + "/deploy/hosts.sh create sensor=10.77.0.3").status, 0);
    expect_hosts_gone_ = false;  // the ssh host is this test's, not the deployment's
    sshd_ = std::make_unique<Background>(
        std::vector<std::string>{"/usr/sbin/ip",
                                 "netns",
                                 "exec",
                                 Netns("sensor"),
                                 "/usr/sbin/sshd",
                                 "-D",
                                 "-e",
                                 "-f",
                                 "/dev/null",
                                 "-o",
                                 "ListenAddress=10.77.0.3",
                                 "-o",
                                 "HostKey=" + dir_ + "/host_key",
                                 "-o",
                                 "AuthorizedKeysFile=" + dir_ + "/authorized_keys",
                                 "-o",
                                 "StrictModes=no",
                                 "-o",
                                 "UsePAM=no",
                                 "-o",
                                 "PermitRootLogin=prohibit-password",
                                 "-o",
                                 "PidFile=none"},
        dir_ + "/sshd.log");
    ASSERT_TRUE(sshd_->WaitForLog("Server listening on 10.77.0.3", std::chrono::seconds(10)))
        << ReadFile(dir_ + "/sshd.log");
    std::vector<std::pair<std::string, std::string>> all = {
        {"    reach: netns sensor\n",
         "    reach: ssh root@sensorbox\n    ssh_config: " + dir_ + "/ssh_config\n"}};
    all.insert(all.end(), edits.begin(), edits.end());
    file_ = DeploymentVariant("two_hosts_netns.yaml", dir_, all);
  }
  // Brings file_ up (wall, law pd, `domain`) in the background into run_, cuts the sensor
  // host's link once the task runs, and returns how long after the cut every process there
  // but sshd was gone (the wait is bounded by `bound_s` + 5 s); joins the run before returning.
  double CutTheLinkMidRun(const std::string& tag, int domain, double bound_s) {
    run_ = TempDir(tag);
    std::thread up([&] {
      last_ = Execute(ImpDeploy(state_) + " up " + file_ + " --law pd --run-dir " + run_ +
                      " -- --domain " + std::to_string(domain) + " --clock wall --timeout 120");
    });
    const bool running = WaitUntilRunning(run_);
    EXPECT_TRUE(running) << ReadFile(run_ + "/imp_run.log");
    double took = -1;
    if (running) {
      std::this_thread::sleep_for(std::chrono::seconds(1));  // into the task: every stream flowing
      EXPECT_FALSE(RemoteProcesses().empty());
      EXPECT_EQ(Execute(kSource + "/deploy/hosts.sh link sensor down").status, 0);
      const auto cut = std::chrono::steady_clock::now();
      imp::test::WaitUntil([&] { return RemoteProcesses().empty(); },
                           std::chrono::milliseconds(static_cast<int>(bound_s * 1000) + 5000));
      took = std::chrono::duration<double>(std::chrono::steady_clock::now() - cut).count();
      EXPECT_EQ(RemoteProcesses(), std::vector<std::string>{});
    }
    up.join();
    Execute(kSource + "/deploy/hosts.sh link sensor up");
    return took;
  }
  // The processes in the sensor host other than sshd's (the component, its shell wrapper).
  std::vector<std::string> RemoteProcesses() const {
    std::vector<std::string> left;
    std::istringstream pids(Execute("ip netns pids " + Netns("sensor")).out);
    for (std::string pid; pids >> pid;) {
      std::string cmdline = ReadFile("/proc/" + pid + "/cmdline");
      std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
      if (!cmdline.empty() && cmdline.rfind("sshd", 0) != 0 &&
          cmdline.rfind("/usr/sbin/sshd", 0) != 0)
        left.push_back(pid + ": " + cmdline.substr(0, 120));
    }
    return left;
  }
  std::string dir_, file_;
  std::unique_ptr<Background> sshd_;
};

TEST_F(SshDeployTest, SshHostRunsItsComponentAndStopsCleanly) {
  StartSshSensor("ssh");
  if (HasFatalFailure() || IsSkipped()) return;
  const std::string one = InProcess("pd");
  const std::string two = Up(file_, "pd", 214);
  ExpectSameNumbers(one, two);
  EXPECT_NE(ReadFile(dir_ + "/sshd.log").find("Accepted publickey for root"), std::string::npos)
      << ReadFile(dir_ + "/sshd.log");
  // Stopped through its SIGTERM path (its summary line), nothing left on the ssh host but sshd.
  EXPECT_NE(ReadFile(run_ + "/pd_force_sensor.log").find("stopped in mode"), std::string::npos)
      << ReadFile(run_ + "/pd_force_sensor.log");
  const CommandResult pids = Execute("ip netns pids " + Netns("sensor"));
  EXPECT_EQ(std::count(pids.out.begin(), pids.out.end(), '\n'), 1) << pids.out;
  sshd_->Stop();
}

// The sensor host has the project installed under a prefix (`prefix:` of the host, as a machine
// with the .deb has it under /usr): its component is PREFIX/bin/imp_force_sensor reading the
// configuration and QoS file of PREFIX/share/impedance_dds, and the run's numbers are the same.
// The prefix's program is wrapped so that its start leaves a mark: the mark, not a path in a
// log, proves which program ran over there.
TEST_F(SshDeployTest, SshHostRunsItsComponentFromAnInstalledPrefix) {
  StartSshSensor("ssh_prefix");
  if (HasFatalFailure() || IsSkipped()) return;
  const std::string prefix = dir_ + "/prefix";
  const CommandResult install = Execute("cmake --install " IMP_BUILD_DIR " --prefix " + prefix);
  ASSERT_EQ(install.status, 0) << install.out;
  const std::string program = prefix + "/bin/imp_force_sensor";
  ASSERT_EQ(std::rename(program.c_str(), (program + ".installed").c_str()), 0);
  std::ofstream(program) << "#!/bin/sh\ntouch " << dir_ << "/prefix_program_ran\nexec " << program
                         << ".installed \"$@\"\n";
  ASSERT_EQ(Execute("chmod +x " + program).status, 0);
  const std::string file = DeploymentVariant(
      "two_hosts_netns.yaml", dir_,
      {{"    reach: netns sensor\n", "    reach: ssh root@sensorbox\n    ssh_config: " + dir_ +
                                         "/ssh_config\n    prefix: " + prefix + "\n"}});
  const std::string one = InProcess("pd");
  const std::string two = Up(file, "pd", 88);
  ExpectSameNumbers(one, two);
  EXPECT_TRUE(std::ifstream(dir_ + "/prefix_program_ran").good())
      << "the sensor host did not run " << program << "\n"
      << last_.out;
  const std::string log = ReadFile(run_ + "/pd_force_sensor.log");
  EXPECT_NE(log.find("QoS " + prefix + "/share/impedance_dds/deploy/config/qos.yaml"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("stopped in mode"), std::string::npos) << log;
  sshd_->Stop();
}

// A silently dead link to the ssh host (its link down: packets dropped, no FIN on either side,
// wall mode): the remote wrapper misses deploy/ssh_run.py's heartbeat (a line every 0.5 s) and
// stops the component after 3 s without one; nothing but sshd is left there within the bound.
// Meanwhile the robot host holds the arm (the controller on the stale Wrench), and this side's
// ssh gives up (ServerAlive 3 x 1 s): imp_run fails the run and stops the rest in stop order.
TEST_F(SshDeployTest, ASilentlyDeadLinkStopsTheRemoteSideWithinTheHeartbeatBound) {
  StartSshSensor("ssh_dead_link");
  if (HasFatalFailure() || IsSkipped()) return;
  constexpr double kBound_s = 3.0 + 0.5 + 2.0;  // silence, a heartbeat period, its stop
  const double took = CutTheLinkMidRun("run_dead_link", 72, kBound_s);
  Execute("rm -f /tmp/imp_ssh_run.two_hosts_netns-*.log");  // the wrapper's log over there
  std::printf("link dead: every remote process gone %.2f s after the cut\n", took);
  EXPECT_GE(took, 0);
  EXPECT_LE(took, kBound_s);
  EXPECT_EQ(last_.status, 1) << last_.out;
  EXPECT_NE(last_.out.find("force_sensor ended early"), std::string::npos) << last_.out;
  const std::string controller = ReadFile(run_ + "/pd_impedance_controller.log");
  EXPECT_NE(controller.find("safe stop at t="), std::string::npos) << controller;
  const std::string joint_io = ReadFile(run_ + "/pd_joint_io.log");
  EXPECT_NE(joint_io.find("stopped in mode"), std::string::npos) << joint_io;
  sshd_->Stop();
}

// Two components on the ssh host (the force sensor and the plant) and a silently dead link:
// both wrappers miss the heartbeat at about the same time, and the remote side stops them in
// imp_run's stop order (ssh_run.py --stop-rank: force_sensor 3 before plant 6) — the plant gets
// its SIGTERM only after the force sensor has ended — within silence + the order wait + stops.
// The wrappers' own log on that host (what they did cannot cross the dead link) gives the times.
TEST_F(SshDeployTest, ADeadLinkStopsTheRemoteComponentsInStopOrder) {
  StartSshSensor("ssh_dead_link_order", {{"name: two_hosts_netns", "name: ssh_stop_order"},
                                         {"  plant: {host: robot}", "  plant: {host: sensor}"}});
  if (HasFatalFailure() || IsSkipped()) return;
  Execute("rm -f /tmp/imp_ssh_run.ssh_stop_order-*.log");
  constexpr double kBound_s = 3.0 + 0.5 + 5.0 + 2.0;  // silence, heartbeat, order wait, stops
  const double took = CutTheLinkMidRun("run_dead_link_order", 74, kBound_s);
  std::printf("link dead: both remote components gone %.2f s after the cut\n", took);
  EXPECT_GE(took, 0);
  EXPECT_LE(took, kBound_s);
  EXPECT_EQ(last_.status, 1) << last_.out;
  const CommandResult logs = Execute("cat /tmp/imp_ssh_run.ssh_stop_order-*.log");
  // "ssh_run: WHAT at SECONDS (stop rank N, pid P)", one per event and wrapper.
  std::map<std::string, double> at;
  const std::regex line(
      "ssh_run: (no heartbeat|the command ended)[^\n]* at ([0-9.]+) \\(stop "
      "rank ([0-9]+)");
  for (std::sregex_iterator m(logs.out.begin(), logs.out.end(), line), end; m != end; ++m)
    at[(*m)[1].str() + " " + (*m)[3].str()] = std::stod((*m)[2].str());
  ASSERT_EQ(at.size(), 4u) << logs.out;
  const double sensor_term = at["no heartbeat 3"], sensor_end = at["the command ended 3"];
  const double plant_term = at["no heartbeat 6"], plant_end = at["the command ended 6"];
  std::printf(
      "remote stop: force_sensor SIGTERM +0 s, ended +%.3f s; plant SIGTERM +%.3f s, ended "
      "+%.3f s\n",
      sensor_end - sensor_term, plant_term - sensor_term, plant_end - sensor_term);
  EXPECT_LE(sensor_end, plant_term) << logs.out;
  // Each stopped through its SIGTERM path, which exits 0.
  const std::regex ended_0("the command ended \\(status 0\\)");
  EXPECT_EQ(std::distance(std::sregex_iterator(logs.out.begin(), logs.out.end(), ended_0),
                          std::sregex_iterator()),
            2)
      << logs.out;
  Execute("rm -f /tmp/imp_ssh_run.ssh_stop_order-*.log");
  sshd_->Stop();
}

}  // namespace
