// imp_run's command line through CLI11: every option's spelling and meaning, the last of a
// repeated option winning, repeatable options, and bad values refused as usage errors before
// anything starts.

#include "run/run_options.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include "imp/cli/app.h"
#include "imp/error.h"

namespace imp::tools {
namespace {

/// Parses `args` into `o`; the CLI11 error's text, or "" on success.
std::string Parse(const std::vector<std::string>& args, RunOptions& o) {
  const auto app = cli::MakeApp("imp_run", "test");
  AddRunOptions(*app, o);
  std::vector<const char*> argv = {"imp_run"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    app->parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(RunOptions, DefaultsAreThoseOfTheUsage) {
  RunOptions o;
  ASSERT_EQ(Parse({}, o), "");
  EXPECT_EQ(o.laws.size(), 3u);
  EXPECT_TRUE(o.all_laws);
  EXPECT_EQ(o.clock, "lockstep");
  EXPECT_EQ(o.default_vendor, "fastdds");
  EXPECT_EQ(o.domain, 0);
  EXPECT_EQ(o.timeout_s, 600);
  EXPECT_EQ(o.record_compression, "zstd");
  EXPECT_TRUE(o.idle_poll);
  EXPECT_TRUE(o.stall_probe);
  EXPECT_FALSE(o.json);
  EXPECT_EQ(o.faults.rearm_at_s, -1);
  CheckRunOptions(o);
  EXPECT_EQ(o.qos, o.config.substr(0, o.config.find_last_of('/')) + "/qos.yaml");
}

TEST(RunOptions, EveryOptionAsDeployAndTheTestsSpellIt) {
  RunOptions o;
  ASSERT_EQ(Parse({"--config",
                   "/c/sys.yaml",
                   "--qos",
                   "/c/q.yaml",
                   "--profile",
                   "rig",
                   "--law",
                   "tanhd",
                   "--clock",
                   "wall",
                   "--vendor",
                   "cyclone",
                   "--vendors",
                   "plant=cyclone,force_sensor=fastdds",
                   "--domain",
                   "147",
                   "--logs",
                   "/tmp",
                   "--json",
                   "--timeout",
                   "30",
                   "--pause",
                   "plant@1:0.5",
                   "--kill",
                   "impedance_controller@1.5",
                   "--restart",
                   "impedance_controller@1.6",
                   "--rearm",
                   "2.5",
                   "--at",
                   "1.5:ip link set x down",
                   "--at",
                   "2.0:ip link set x up",
                   "--interface",
                   "10.0.0.1",
                   "--peer",
                   "10.0.0.2",
                   "--peer",
                   "10.0.0.3",
                   "--multicast",
                   "--discovery-server",
                   "10.0.0.9:11811",
                   "--status-file",
                   "/tmp/s.json",
                   "--record",
                   "/tmp/r.mcap",
                   "--record-compression",
                   "lz4",
                   "--idle-poll",
                   "off",
                   "--stall-probe",
                   "off"},
                  o),
            "");
  EXPECT_EQ(o.config, "/c/sys.yaml");
  EXPECT_EQ(o.qos, "/c/q.yaml");
  EXPECT_EQ(o.profile, "rig");
  ASSERT_EQ(o.laws.size(), 1u);
  EXPECT_EQ(o.laws[0], ParseLaw("tanhd"));
  EXPECT_FALSE(o.all_laws);
  EXPECT_TRUE(o.wall());
  EXPECT_EQ(o.VendorOf("plant"), "cyclone");
  EXPECT_EQ(o.VendorOf("force_sensor"), "fastdds");
  EXPECT_EQ(o.VendorOf("joint_io"), "cyclone");
  EXPECT_EQ(o.domain, 147);
  EXPECT_TRUE(o.json);
  EXPECT_EQ(o.timeout_s, 30);
  EXPECT_EQ(o.faults.pause, "plant@1:0.5");
  EXPECT_EQ(o.faults.kill, "impedance_controller@1.5");
  EXPECT_EQ(o.faults.restart, "impedance_controller@1.6");
  EXPECT_EQ(o.faults.rearm_at_s, 2.5);
  EXPECT_EQ(o.faults.at,
            (std::vector<std::string>{"1.5:ip link set x down", "2.0:ip link set x up"}));
  EXPECT_EQ(o.interface_address, "10.0.0.1");
  EXPECT_EQ(o.peers, (std::vector<std::string>{"10.0.0.2", "10.0.0.3"}));
  EXPECT_TRUE(o.multicast);
  EXPECT_EQ(o.discovery_servers, std::vector<std::string>{"10.0.0.9:11811"});
  EXPECT_EQ(o.status_file, "/tmp/s.json");
  EXPECT_EQ(o.record, "/tmp/r.mcap");
  EXPECT_EQ(o.record_compression, "lz4");
  EXPECT_FALSE(o.idle_poll);
  EXPECT_FALSE(o.stall_probe);
}

TEST(RunOptions, TheLastOfARepeatedOptionWins) {
  // imp_deploy appends the user's options after its own.
  RunOptions o;
  ASSERT_EQ(Parse({"--domain", "3", "--clock", "wall", "--domain", "4", "--clock", "lockstep",
                   "--json", "--json"},
                  o),
            "");
  EXPECT_EQ(o.domain, 4);
  EXPECT_EQ(o.clock, "lockstep");
}

TEST(RunOptions, BadValuesAreUsageErrorsNamingTheOption) {
  const auto error = [](const std::vector<std::string>& args) {
    RunOptions o;
    return Parse(args, o);
  };
  EXPECT_EQ(error({"--domain", "231"}), "--domain: expected an integer in 0..230, got '231'");
  EXPECT_EQ(error({"--law", "pid"}).rfind("--law: unknown control law 'pid'", 0), 0u);
  EXPECT_EQ(error({"--clock", "sundial"}).rfind("--clock: unknown clock 'sundial'", 0), 0u);
  EXPECT_EQ(error({"--vendor", "rti"}),
            "--vendor: unknown vendor 'rti' (expected fastdds or cyclone)");
  EXPECT_EQ(error({"--vendors", "robot=cyclone"}),
            "--vendors: unknown process 'robot' (a process of the system, recorder or live)");
  EXPECT_EQ(error({"--vendors", "plant"}), "--vendors: expected NAME=VENDOR, got 'plant'");
  EXPECT_EQ(error({"--vendors", "plant=rti"}),
            "--vendors: plant: unknown vendor 'rti' (expected fastdds or cyclone)");
  EXPECT_NE(error({"--record-compression", "brotli"}).find("--record-compression: "),
            std::string::npos);
  EXPECT_EQ(error({"--idle-poll", "maybe"}), "--idle-poll: expected on or off, got 'maybe'");
  EXPECT_NE(error({"--timeout", "-1"}).find("--timeout: expected"), std::string::npos);
  EXPECT_NE(error({"--launch", "/nonexistent/plan.tsv"}).find("cannot read launch plan"),
            std::string::npos);
  EXPECT_NE(error({"--bogus", "1"}).find("--bogus"), std::string::npos);
  EXPECT_NE(error({"--config"}).find("--config"), std::string::npos);
}

TEST(RunOptions, UnwritableFoldersAreRefusedBeforeAnythingStarts) {
  const auto error = [](const std::vector<std::string>& args) {
    RunOptions o;
    EXPECT_EQ(Parse(args, o), "");
    try {
      CheckRunOptions(o);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({"--record", "/nonexistent/x.mcap"}),
            "--record /nonexistent/x.mcap: folder /nonexistent does not exist or is not writable");
  EXPECT_EQ(error({"--logs", "/nonexistent"}), "--logs /nonexistent: not a writable folder");
  EXPECT_EQ(error({"--record", ::testing::TempDir() + "/x.mcap"}), "");
  // Addresses are checked here too, before any process (or participant) exists.
  EXPECT_EQ(error({"--peer", "notanip"}),
            "--peer: 'notanip' is not an IPv4 address (expected e.g. 10.0.0.2)");
  EXPECT_EQ(error({"--peer", "10.0.0.2", "--peer", "10.0.0"}),
            "--peer: '10.0.0' is not an IPv4 address (expected e.g. 10.0.0.2)");
  EXPECT_EQ(error({"--interface", "999.1.1.1"}),
            "--interface: '999.1.1.1' is not an IPv4 address (expected e.g. 10.0.0.2)");
  EXPECT_EQ(error({"--interface", "10.0.0.1", "--peer", "10.0.0.2"}), "");
  // --observe NAME=PID (imp_deploy's imp_bridge): a Diagnostics name and a pid.
  EXPECT_EQ(error({"--observe", "bridge=12"}), "");
  EXPECT_EQ(error({"--observe", "bridge"}),
            "--observe bridge: expected NAME=PID, NAME in lowercase letters and '_'");
  EXPECT_EQ(error({"--observe", "Bridge-1=12"}),
            "--observe Bridge-1=12: expected NAME=PID, NAME in lowercase letters and '_'");
  EXPECT_NE(error({"--observe", "bridge=0"}).find("--observe bridge: expected an integer"),
            std::string::npos);
}

TEST(RunOptions, ObserveIsRepeatable) {
  RunOptions o;
  ASSERT_EQ(Parse({"--observe", "bridge=12", "--observe", "relay=34"}, o), "");
  CheckRunOptions(o);
  EXPECT_EQ(o.observed, (std::vector<std::pair<std::string, int>>{{"bridge", 12}, {"relay", 34}}));
}

// Without --logs every run gets a fresh folder of its own (concurrent runs never share logs);
// with it, the folder given.
TEST(RunOptions, EachRunWithoutLogsGetsAFreshFolder) {
  RunOptions a, b, given;
  ASSERT_EQ(Parse({}, a), "");
  ASSERT_EQ(Parse({}, b), "");
  ASSERT_EQ(Parse({"--logs", ::testing::TempDir()}, given), "");
  EXPECT_TRUE(a.logs.empty());
  CreateLogFolder(a);
  CreateLogFolder(b);
  CreateLogFolder(given);
  EXPECT_EQ(a.logs.rfind("/tmp/imp_run.", 0), 0u) << a.logs;
  EXPECT_NE(a.logs, b.logs);
  EXPECT_EQ(::access(a.logs.c_str(), W_OK | X_OK), 0) << a.logs;
  EXPECT_EQ(::access(b.logs.c_str(), W_OK | X_OK), 0) << b.logs;
  EXPECT_EQ(given.logs, ::testing::TempDir());
  EXPECT_EQ(::rmdir(a.logs.c_str()), 0);
  EXPECT_EQ(::rmdir(b.logs.c_str()), 0);
}

}  // namespace
}  // namespace imp::tools
