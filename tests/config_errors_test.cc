// The configuration error contract of every process binary (docs/running.md): a bad
// configuration, QoS file or command line stops the process with exit status 2 and a message
// with file:line, key and reason — before it touches DDS. Each process loads only its own
// section(s) of the system file (and the shared ones it needs): a bad value in another
// process's section does not stop it.
//
// "Before DDS" is observed, not assumed: each binary runs under strace (-f, all threads and
// children), and the trace must show no AF_INET socket. Both Fast DDS and Cyclone DDS open
// their UDP sockets when a participant is created, and nothing else in these processes opens
// one; the positive control (StraceSeesTheParticipantOfAValidStart) shows the same probe does
// see a participant when a process is started correctly.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Per test process: ctest runs these tests in parallel, other checkouts may run them too.
std::string Dir() {
  return ::testing::TempDir() + "/imp_config_errors_" + std::to_string(getpid());
}

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = Dir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

int LineOf(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

/// A child under strace; its stdout and stderr go to `log`, the syscall trace to `trace`.
struct Traced {
  pid_t pid = -1;
  std::string log, trace;
};

Traced Start(const std::string& binary, const std::vector<std::string>& args,
             const std::string& tag) {
  Traced t;
  t.log = Dir() + "/" + tag + ".log";
  t.trace = Dir() + "/" + tag + ".strace";
  unlink(t.log.c_str());  // nothing from an earlier run may be read as this one's
  unlink(t.trace.c_str());
  std::vector<std::string> argv = {"/usr/bin/strace",
                                   "-f",
                                   "-q",
                                   "-e",
                                   "trace=socket",
                                   "-o",
                                   t.trace,
                                   "--",
                                   std::string(IMP_BIN_DIR) + "/" + binary};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> raw;
  for (std::string& a : argv) raw.push_back(a.data());
  raw.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, t.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 2, 1);  // stdout (--help, --version) into the log
  const int rc = posix_spawn(&t.pid, raw[0], &actions, nullptr, raw.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(rc, 0) << "cannot start strace";
  return t;
}

/// Waits up to `seconds` for the child; its exit status, or -1 if it had to be killed.
int Wait(const Traced& t, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (waitpid(t.pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > until) {
      kill(t.pid, SIGKILL);
      waitpid(t.pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // polling waitpid, not a sync
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// True once strace has seen the traced process exit.
bool Exited(const Traced& t) { return Read(t.trace).find("+++ exited with") != std::string::npos; }

bool OpenedAnInetSocket(const std::string& trace) {
  return Read(trace).find("socket(AF_INET") != std::string::npos;
}

class ConfigErrors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_EQ(access("/usr/bin/strace", X_OK), 0) << "strace missing (tools/install_deps.sh)";
    std::system(("mkdir -p " + Dir()).c_str());
  }

  /// Runs `binary args` and checks exit status 2, no DDS, and every `expect` in the message.
  void ExpectRefused(const std::string& binary, const std::vector<std::string>& args,
                     const std::vector<std::string>& expect, const std::string& tag) {
    const Traced t = Start(binary, args, binary + "_" + tag);
    const int status = Wait(t, 30);
    const std::string log = Read(t.log);
    EXPECT_EQ(status, 2) << binary << " " << tag << ":\n" << log;
    for (const std::string& e : expect) {
      EXPECT_NE(log.find(e), std::string::npos) << binary << " " << tag << ": no '" << e << "' in\n"
                                                << log;
    }
    // The trace is complete (strace saw the exit), and it has no DDS socket in it.
    EXPECT_NE(Read(t.trace).find("+++ exited with 2 +++"), std::string::npos) << Read(t.trace);
    EXPECT_FALSE(OpenedAnInetSocket(t.trace)) << binary << " " << tag << " touched DDS:\n"
                                              << Read(t.trace);
  }

  /// Runs `binary args` and checks that it gets past its configuration: it opens its DDS
  /// sockets, and exits 0 when asked to stop, as imp_run would.
  void ExpectStarts(const std::string& binary, const std::vector<std::string>& args,
                    const std::string& tag) {
    const Traced t = Start(binary, args, binary + "_" + tag);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    bool seen = false;
    while (!seen && std::chrono::steady_clock::now() < until && !Exited(t)) {
      seen = OpenedAnInetSocket(t.trace);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling the trace file
    }
    // The traced process (the first pid in the trace) is asked to stop; strace then exits with
    // its status.
    const pid_t traced = static_cast<pid_t>(std::atol(Read(t.trace).c_str()));
    ASSERT_GT(traced, 0) << Read(t.trace);
    kill(traced, SIGTERM);
    const int status = Wait(t, 30);
    EXPECT_TRUE(seen) << binary << " " << tag << ": no AF_INET socket in\n"
                      << Read(t.trace) << "\nlog:\n"
                      << Read(t.log);
    EXPECT_EQ(status, 0) << binary << " " << tag << ":\n" << Read(t.log);
  }

  const std::string config_ = Read(IMP_DEFAULT_CONFIG);
  const std::string qos_ = Read(IMP_DEFAULT_QOS);
};

// The binaries that load the whole system configuration (the composition, with the profile).
const std::vector<std::string> kWholeSystem = {"imp_plant", "imp_run", "imp_reproduce"};

// A configuration with one error, its path, what the message must contain and which binaries
// own the broken value (all of them: empty).
struct BadFile {
  std::string tag, path;
  std::vector<std::string> expect;  ///< the first one is "path:line:" (syntax: "path:")
  std::vector<std::string> owners;  ///< besides kWholeSystem; empty: every binary
};

bool Owns(const BadFile& f, const std::string& binary) {
  return f.owners.empty() ||
         std::find(f.owners.begin(), f.owners.end(), binary) != f.owners.end() ||
         std::find(kWholeSystem.begin(), kWholeSystem.end(), binary) != kWholeSystem.end();
}

std::vector<BadFile> BadConfigs(const std::string& config) {
  std::vector<BadFile> out;
  const auto add = [&](const std::string& tag, const std::string& from, const std::string& to,
                       const std::string& key, const std::string& reason,
                       std::vector<std::string> owners) {
    const std::string text = Replace(config, from, to);
    const std::string path = Write("config_" + tag + ".yaml", text);
    out.push_back(
        {tag,
         path,
         {path + ":" + std::to_string(LineOf(text, to.substr(to.find_first_not_of(' ')))) + ":",
          key, reason},
         std::move(owners)});
  };
  const std::string controller = "imp_impedance_controller";
  // yaml-cpp reports a syntax error where it noticed it (here two lines further down).
  add("syntax", "  duration_s: 10.0", "  duration_s: [10.0", "", "YAML syntax error", {});
  out.back().expect[0] =
      out.back().path + ":" + std::to_string(LineOf(config, "  duration_s: 10.0") + 2) + ":1:";
  add("unknown_key", "    Kv: [60, 60]", "    Kvv: [60, 60]", "controller.gains",
      "unknown key 'Kvv'", {controller});
  add("wrong_type", "  h_s: 0.0025", "  h_s: fast", "timing.h_s", "expected a number", {});
  add("unknown_section", "force_sensor:\n", "force_sensr:\n", "force_sensr",
      "unknown key 'force_sensr'", {});
  add("out_of_range", "  substeps: 20", "  substeps: 0", "plant.substeps", "must be in [1, 10000]",
      {"imp_plant"});
  add("eq33", "    Kv: [60, 60]", "    Kv: [1, 1]", "controller.gains.Kv", "eq. 33", {controller});
  // An unknown key in each process's own section, and the sections several processes share.
  add("robot", "  m1_kg: 23.902", "  m1_kgg: 23.902", "robot", "unknown key 'm1_kgg'",
      {"imp_joint_io", "imp_trajectory_generator", controller});
  add("force_sensor", "  bias_samples: 200", "  bias_samplez: 200", "force_sensor",
      "unknown key 'bias_samplez'", {"imp_force_sensor"});
  add("ft_device", "  device: sim ", "  device: ati ", "force_sensor.device",
      "expected sim or netft, got 'ati'", {"imp_force_sensor"});
  add("netft_port", "    port: 49152", "    port: 70000", "force_sensor.netft.port",
      "must be 1..65535", {"imp_force_sensor"});
  add("joint_io", "  velocity_cutoff_hz: 0", "  velocity_cutof_hz: 0", "joint_io",
      "unknown key 'velocity_cutof_hz'", {"imp_joint_io"});
  add("trajectory", "  segments:", "  segmentz:", "trajectory", "unknown key 'segmentz'",
      {"imp_trajectory_generator"});
  // The controller's own safe hold uses joint_io's torque limits and damping.
  add("tau_limit", "  tau_limit_Nm: [150.0, 15.0]", "  tau_limit_Nm: [0.0, 15.0]",
      "joint_io.tau_limit_Nm", "limits must be positive", {"imp_joint_io", controller});
  // Issue 18: a number beyond its physical range (row 8), a second YAML document (row 9).
  add("range", "    Kp: [600, 600]", "    Kp: [1e308, 600]", "controller.gains.Kp[0]",
      "1e+308 is outside the allowed range [0, 1e+06] N/m", {controller});
  const std::string last = "    k_e_N_m: 10000.0            # eq. (6)\n";  // the file's end
  add("second_document", last, last + "---\ntiming: {h_s: .nan}\n", "", "a second YAML document",
      {});
  out.back().expect[0] = out.back().path + ":" + std::to_string(LineOf(config, last) + 1) + ":1:";
  return out;
}

std::vector<BadFile> BadQos(const std::string& qos) {
  std::vector<BadFile> out;
  const auto add = [&](const std::string& tag, const std::string& from, const std::string& to,
                       const std::string& key, const std::string& reason) {
    const std::string text = Replace(qos, from, to);
    const std::string path = Write("qos_" + tag + ".yaml", text);
    out.push_back(
        {tag, path, {path + ":" + std::to_string(LineOf(text, to)) + ":", key, reason}, {}});
  };
  add("syntax", "{reliable: false, history: 1}\n  diagnostics",
      "{reliable: false, history: 1\n  diagnostics", "", "YAML syntax error");
  out.back().expect[0] =
      out.back().path + ":" +  // where yaml-cpp noticed it: the next line
      std::to_string(LineOf(qos, "{reliable: false, history: 1}\n  diagnostics") + 1) + ":";
  add("unknown_key", "history: 1, deadline_periods", "histroy: 1, deadline_periods",
      "wall.periodic", "unknown key 'histroy'");
  add("wrong_type", "reliable: false, history: 1, deadline",
      "reliable: maybe, history: 1, deadline", "wall.periodic.reliable", "expected true or false");
  add("out_of_range", "deadline_periods: 2", "deadline_periods: -2",
      "wall.periodic.deadline_periods", "must be positive");
  return out;
}

const char* const kProcesses[] = {"imp_plant",
                                  "imp_force_sensor",
                                  "imp_joint_io",
                                  "imp_trajectory_generator",
                                  "imp_impedance_controller",
                                  "imp_run"};

TEST_F(ConfigErrors, EveryProcessRefusesEveryKindOfErrorInWhatItLoads) {
  for (const BadFile& f : BadConfigs(config_)) {
    for (const char* binary : kProcesses) {
      if (!Owns(f, binary)) continue;
      ExpectRefused(binary, {"--config", f.path, "--qos", IMP_DEFAULT_QOS, "--domain", "216"},
                    f.expect, "config_" + f.tag);
    }
    if (Owns(f, "imp_bridge")) {
      ExpectRefused(
          "imp_bridge",
          {"--config", f.path, "--qos", IMP_DEFAULT_QOS, "--domain", "216", "--b-sources", "plant"},
          f.expect, "bridge_config_" + f.tag);
    }
    // No DDS at all, same contract.
    ExpectRefused("imp_reproduce", {"--config", f.path, "--law", "pd"}, f.expect,
                  "config_" + f.tag);
  }
}

TEST_F(ConfigErrors, ABadValueInAnotherProcesssSectionDoesNotStopAProcess) {
  for (const BadFile& f : BadConfigs(config_)) {
    for (const char* binary : kProcesses) {
      if (Owns(f, binary)) continue;
      ExpectStarts(binary, {"--config", f.path, "--qos", IMP_DEFAULT_QOS, "--domain", "218"},
                   "starts_" + f.tag);
    }
    if (!Owns(f, "imp_bridge")) {
      ExpectStarts(
          "imp_bridge",
          {"--config", f.path, "--qos", IMP_DEFAULT_QOS, "--domain", "218", "--b-sources", "plant"},
          "bridge_starts_" + f.tag);
    }
  }
}

TEST_F(ConfigErrors, EveryProcessRefusesEveryKindOfQosError) {
  for (const BadFile& f : BadQos(qos_)) {
    for (const char* binary : kProcesses) {
      ExpectRefused(binary, {"--config", IMP_DEFAULT_CONFIG, "--qos", f.path, "--domain", "216"},
                    f.expect, "qos_" + f.tag);
    }
    ExpectRefused("imp_rogue", {"--domain", "216", "--kind", "nan", "--qos", f.path}, f.expect,
                  "qos_" + f.tag);
    ExpectRefused("imp_bridge", {"--domain", "216", "--b-sources", "plant", "--qos", f.path},
                  f.expect, "bridge_qos_" + f.tag);
  }
}

TEST_F(ConfigErrors, LawOverrideBreakingEq33IsAConfigurationError) {
  // Valid for Hogan's law (which does not need eq. 33), broken for --law pd.
  const std::string text =
      Replace(Replace(config_, "  law: pd", "  law: hogan"), "    Kv: [60, 60]", "    Kv: [1, 1]");
  const std::string path = Write("config_hogan_small_kv.yaml", text);
  const std::vector<std::string> expect = {
      path + ":" + std::to_string(LineOf(text, "Kv: [1, 1]")) + ":", "controller.gains.Kv",
      "eq. 33", "with --law pd"};
  ExpectRefused("imp_impedance_controller", {"--config", path, "--domain", "216", "--law", "pd"},
                expect, "law");
  ExpectRefused("imp_plant", {"--config", path, "--domain", "216", "--law", "pd"}, expect, "law");
  // joint_io has no law: the override is only checked for spelling there.
  ExpectStarts("imp_joint_io",
               {"--config", path, "--qos", IMP_DEFAULT_QOS, "--domain", "218", "--law", "pd"},
               "law");
  ExpectRefused("imp_reproduce", {"--config", path, "--law", "pd"}, expect, "law");
  // imp_run runs every law by default: pd and tanhd break eq. 33 with these gains.
  ExpectRefused("imp_run", {"--config", path, "--domain", "216"}, expect, "law_all");
}

TEST_F(ConfigErrors, EveryProcessRefusesBadCommandLineOptions) {
  const struct {
    std::vector<std::string> args;
    std::string expect;
  } cases[] = {
      {{"--bogus"}, "usage error: The following argument was not expected: --bogus"},
      {{"--domain", "x"}, "--domain: expected an integer in 0..230, got 'x'"},
      {{"--domain", "231"}, "--domain: expected an integer in 0..230, got '231'"},
      {{"--vendor", "rti"}, "--vendor: unknown vendor 'rti'"},
      {{"--clock", "sundial"}, "--clock: unknown clock 'sundial'"},
      {{"--law", "pid"}, "--law: unknown control law 'pid'"},
      {{"--config"}, "usage error: --config: 1 required TEXT missing"},
  };
  for (const char* binary : kProcesses) {
    int n = 0;
    for (const auto& c : cases) {
      ExpectRefused(binary, c.args, {c.expect}, "cli" + std::to_string(n++));
    }
    if (std::string(binary) != "imp_run")  // a process option, which imp_run passes
      ExpectRefused(binary, {"--observers", "9"},
                    {"--observers: expected an integer in 0..8, got '9'"}, "cli_observers");
  }
  ExpectRefused("imp_reproduce", {"--bogus"}, {"imp_reproduce: usage error: ", "--bogus"}, "cli");
  ExpectRefused("imp_reproduce", {"--law", "pid"},
                {"imp_reproduce: usage error: --law: unknown control law 'pid'"}, "cli_law");
  const struct {
    std::vector<std::string> args;
    std::string expect;
  } rogue[] = {
      {{"--domain", "216", "--kind", "nan", "--bogus"}, "argument was not expected: --bogus"},
      {{"--domain", "many", "--kind", "nan"}, "--domain: expected an integer in 0..230"},
      {{"--domain", "216", "--kind", "nan", "--count", "-3"}, "--count: expected an integer"},
      {{"--domain", "216", "--kind", "gentle"},
       "--kind: expected nan, huge, old, repeat, step or watch"},
      {{"--domain", "216", "--kind", "nan", "--vendor", "rti"}, "--vendor: unknown vendor"},
      {{"--kind", "nan"}, "--domain is required"},
  };
  int n = 0;
  for (const auto& c : rogue)
    ExpectRefused("imp_rogue", c.args, {c.expect}, "cli" + std::to_string(n++));
  const struct {
    std::vector<std::string> args;
    std::string expect;
  } bridge[] = {
      {{"--domain", "216"}, "--b-sources LIST is required"},
      {{"--domain", "216", "--b-sources", "plant", "--b-vendor", "rti"},
       "--b-vendor: unknown vendor 'rti'"},
      {{"--domain", "216", "--b-sources", "plant", "--b-domain", "999"},
       "--b-domain: expected an integer in 0..230"},
      {{"--domain", "216", "--b-sources", "plant", "--b-vendor", "fastdds"},
       "side B is side A (same vendor and domain)"},
      {{"--domain", "216", "--b-sources", "plant,,joint_io"}, "--b-sources"},
  };
  n = 0;
  for (const auto& c : bridge)
    ExpectRefused("imp_bridge", c.args, {c.expect}, "bridge_cli" + std::to_string(n++));
  ExpectRefused("imp_record", {"--domain", "216"}, {"--output FILE is required"}, "record_cli");
}

TEST_F(ConfigErrors, ImpRunRefusesBeforeAnythingStartsWhatARunWouldFindOutLate) {
  const struct {
    std::vector<std::string> args;
    std::string expect;
  } cases[] = {
      {{"--record", "/nonexistent/x.mcap"}, "--record /nonexistent/x.mcap: folder /nonexistent"},
      {{"--record-compression", "brotli"}, "--record-compression: unknown compression 'brotli'"},
      {{"--logs", "/nonexistent"}, "--logs /nonexistent: not a writable folder"},
      {{"--kill", "robot@3"}, "--kill: unknown process 'robot'"},
      {{"--kill", "plant@3", "--restart", "plant@2"}, "--restart: must come after the --kill"},
      {{"--at", "3:"}, "--at: expected T:COMMAND, got '3:'"},
  };
  int n = 0;
  for (const auto& c : cases) {
    ExpectRefused("imp_run", c.args, {"imp_run: usage error: " + c.expect},
                  "run_cli" + std::to_string(n++));
  }
}

TEST_F(ConfigErrors, StraceSeesTheParticipantOfAValidStart) {
  // The positive control of the probe: a correctly configured process opens its DDS sockets
  // (it then waits for peers that never come; it is stopped once the socket is seen).
  for (const char* vendor : {"fastdds", "cyclone"}) {
    ExpectStarts("imp_joint_io",
                 {"--config", IMP_DEFAULT_CONFIG, "--domain", "217", "--vendor", vendor},
                 std::string("valid_") + vendor);
  }
}

// --miss-timeline is an observation aid: a file that cannot be written is a warning naming it,
// and the process runs on (imp_run then counts its misses as untimed) and stops with 0.
TEST_F(ConfigErrors, AnUnwritableMissTimelineIsAWarningAndTheProcessRunsOn) {
  const std::string file = "/nonexistent/x.misses";
  for (const char* binary : {"imp_plant", "imp_force_sensor", "imp_joint_io",
                             "imp_trajectory_generator", "imp_impedance_controller"}) {
    const Traced t = Start(binary,
                           {"--config", IMP_DEFAULT_CONFIG, "--domain", "218", "--clock", "wall",
                            "--miss-timeline", file},
                           std::string(binary) + "_timeline");
    const std::string warning = "miss timeline " + file + ": cannot write";
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (Read(t.log).find("(no miss timeline kept)") == std::string::npos &&
           std::chrono::steady_clock::now() < until && !Exited(t)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // polling the log file
    }
    EXPECT_FALSE(Exited(t)) << binary << ":\n" << Read(t.log);
    const std::string log = Read(t.log);
    EXPECT_NE(log.find(warning), std::string::npos) << binary << ":\n" << log;
    EXPECT_NE(log.find("(no miss timeline kept)"), std::string::npos) << binary << ":\n" << log;
    const pid_t traced = static_cast<pid_t>(std::atol(Read(t.trace).c_str()));
    ASSERT_GT(traced, 0) << Read(t.trace);
    kill(traced, SIGTERM);
    EXPECT_EQ(Wait(t, 30), 0) << binary << ":\n" << Read(t.log);
  }
}

TEST_F(ConfigErrors, EveryProcessHasAVersion) {
  for (const char* binary : {"imp_plant", "imp_force_sensor", "imp_joint_io",
                             "imp_trajectory_generator", "imp_impedance_controller", "imp_record",
                             "imp_bridge", "imp_replay", "imp_rogue", "imp_wake_probe"}) {
    const Traced t = Start(binary, {"--version"}, std::string(binary) + "_version");
    EXPECT_EQ(Wait(t, 30), 0) << binary << ":\n" << Read(t.log);
    // "NAME VERSION (git COMMIT)"
    EXPECT_TRUE(std::regex_search(
        Read(t.log), std::regex(std::string("^") + binary + " [0-9]+\\.[0-9]+\\.[0-9]+ \\(git ")))
        << binary << ": " << Read(t.log);
    EXPECT_FALSE(OpenedAnInetSocket(t.trace)) << binary;
  }
}

}  // namespace
