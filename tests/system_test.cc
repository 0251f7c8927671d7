// The distributed system for real: imp_run starts the five processes on their own DDS domain,
// and the scores it computes from the ControllerState stream are compared with the in-process
// reproduction.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/run_report.h"
#include "support/command.h"
#include "support/machine_pause.h"

namespace imp {
namespace {

using test::CommandResult;
using test::Execute;

CommandResult ImpRun(const std::string& args, int domain) {
  return Execute(std::string(IMP_RUN_EXE) + " --json --logs " + ::testing::TempDir() +
                 " --domain " + std::to_string(domain) + " " + args);
}

using test::JsonLines;
using test::JsonText;

// The number after "key": in a JSON line; a missing key fails the test (NaN then fails every
// comparison too).
double Number(const std::string& json, const std::string& key, int index = -1) {
  const double v = test::JsonNumber(json, key, index);
  if (std::isnan(v)) ADD_FAILURE() << "no " << key << " in " << json;
  return v;
}

// A fault run with imp_record taking every topic, so that the recording up to the fault can be
// judged too (imp_run reads it back: recording_gaps_before_fault).
CommandResult RecordedFaultRun(const std::string& fault, int domain) {
  const std::string file = ::testing::TempDir() + "/fault_" + std::to_string(domain) + ".mcap";
  return ImpRun("--vendor fastdds --law pd --clock wall --record " + file +
                    " --record-compression lz4 " + fault,
                domain);
}

// The recording up to the fault: the 5 counted streams (JointState, Wrench, the plant's 3) without
// a hole, and every ControllerState imp_run received before the fault in the file. `out`: the
// run's whole output, which names the streams with a hole.
void ExpectRecordingCompleteBeforeFault(const std::string& j, const std::string& out) {
  EXPECT_GE(Number(j, "recording_streams_before_fault"), 5.0) << j;
  EXPECT_GT(Number(j, "recording_states_before_fault"), 0.0) << j;
  EXPECT_EQ(Number(j, "recording_gaps_before_fault"), 0.0) << out;
}

void ExpectRelativelyEqual(double a, double b, const char* what) {
  EXPECT_LE(std::abs(a - b), 1e-9 * std::max(std::abs(a), std::abs(b)))
      << what << ": " << a << " vs " << b;
}

// Runs all three laws distributed and checks each against RunExperiment in this process.
void ExpectSameAsInProcess(const std::string& vendor_args, int domain) {
  const CommandResult r = ImpRun(vendor_args + " --law all", domain);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::vector<std::string> runs = JsonLines(r.out);
  ASSERT_EQ(runs.size(), 3u) << r.out;
  const SystemConfig config = LoadSystemConfig(IMP_DEFAULT_CONFIG);
  for (const std::string& json : runs) {
    const Law law = ParseLaw(JsonText(json, "law"));
    const RunMetrics m = RunExperiment(config, law);
    SCOPED_TRACE(LawName(law));
    EXPECT_EQ(Number(json, "received"), Number(json, "expected"));
    ExpectRelativelyEqual(Number(json, "xi_L2_m"), m.xi_L2_m, "xi_L2_m");
    ExpectRelativelyEqual(Number(json, "xi_dot_L2_m_s"), m.xi_dot_L2_m_s, "xi_dot_L2_m_s");
    ExpectRelativelyEqual(Number(json, "f_max_N"), m.f_max_N, "f_max_N");
    ExpectRelativelyEqual(Number(json, "tau_peak_Nm", 0), m.tau_peak_Nm(0), "tau_peak_Nm[0]");
    ExpectRelativelyEqual(Number(json, "tau_peak_Nm", 1), m.tau_peak_Nm(1), "tau_peak_Nm[1]");
  }
}

TEST(Lockstep, FastDdsEverywhereEqualsInProcessAndRepeats) {
  ExpectSameAsInProcess("--vendor fastdds", 140);
  const CommandResult a = ImpRun("--vendor fastdds --law tanhd", 141);
  const CommandResult b = ImpRun("--vendor fastdds --law tanhd", 141);
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  ASSERT_EQ(JsonLines(a.out).size(), 1u);
  // The scores are identical to the last digit (the timing figures differ).
  const Json ja = test::ParseJson(JsonLines(a.out)[0]), jb = test::ParseJson(JsonLines(b.out)[0]);
  const Json scores = RunJson({ParseLaw("tanhd"), "", {}});  // the keys of the scores
  for (const auto& score : scores.items()) {
    EXPECT_EQ(ja.at(score.key()), jb.at(score.key())) << score.key();
  }
}

TEST(Lockstep, CycloneEverywhereEqualsInProcess) { ExpectSameAsInProcess("--vendor cyclone", 142); }

TEST(Lockstep, MixedVendorsEqualInProcess) {
  // The sensor side and the plant on Cyclone, the robot side on Fast DDS.
  ExpectSameAsInProcess("--vendor fastdds --vendors plant=cyclone,force_sensor=cyclone", 143);
}

// imp_run paused (SIGSTOP) for 6 s as soon as its lockstep run is under way: the processes step
// on without it (nothing in lockstep waits for the scorer), the controller's state writer keeps
// the last 1,000, and imp_run, resumed, can never receive the rest. It must say so and exit 1
// within seconds of the plant's end, not wait for its --timeout (600 s). 6 s cover the 1,000
// steps at 170 steps/s or more. About 15 s.
TEST(Lockstep, StatesLostByAPausedImpRunEndTheRunWithTheCause) {
  const std::string dir = ::testing::TempDir() + "/lost_states";
  const std::string status = dir + "/status.json", out = dir + "/out.txt";
  ASSERT_EQ(Execute("mkdir -p " + dir).status, 0);
  ASSERT_EQ(Execute("(" IMP_RUN_EXE " --law pd --vendor fastdds --domain 95 --logs " + dir +
                    " --status-file " + status + " > " + out + " 2>&1; echo \"exit=$?\" >> " + out +
                    ") > /dev/null 2>&1 &")
                .status,
            0);
  ASSERT_TRUE(test::WaitUntil(
      [&] { return test::ReadText(status).find("\"phase\":\"running\"") != std::string::npos; },
      std::chrono::seconds(60)))
      << test::ReadText(out);
  const double pid = test::JsonNumber(test::ReadText(status), "imp_run_pid");
  ASSERT_GT(pid, 1.0) << test::ReadText(status);
  const auto started = std::chrono::steady_clock::now();
  ASSERT_EQ(kill(static_cast<pid_t>(pid), SIGSTOP), 0);
  std::this_thread::sleep_for(std::chrono::seconds(6));  // the fault: a 6 s pause of imp_run
  ASSERT_EQ(kill(static_cast<pid_t>(pid), SIGCONT), 0);
  ASSERT_TRUE(
      test::WaitUntil([&] { return test::ReadText(out).find("exit=") != std::string::npos; },
                      std::chrono::seconds(120)))
      << test::ReadText(out);
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::string text = test::ReadText(out);
  EXPECT_NE(text.find("exit=1"), std::string::npos) << text;
  EXPECT_NE(text.find("ControllerStates came (none for 5 s)"), std::string::npos) << text;
  EXPECT_NE(text.find("the run cannot be scored"), std::string::npos) << text;
  EXPECT_LT(took_s, 60.0) << text;  // the plant's end + 5 s + the stop, not --timeout
  std::printf("imp_run ended %.1f s after its pause began\n", took_s);
}

// The 10 s task at 400 Hz in wall time with `vendor_flags`, on DDS domain `domain`.
void ExpectWallRunTracksLockstepWithoutMisses(const std::string& vendor_flags, int domain) {
  const CommandResult r = ImpRun(vendor_flags + " --law pd --clock wall", domain);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::vector<std::string> runs = JsonLines(r.out);
  ASSERT_EQ(runs.size(), 1u) << r.out;
  const SystemConfig config = LoadSystemConfig(IMP_DEFAULT_CONFIG);
  const double lockstep = RunExperiment(config, ParseLaw("pd")).xi_L2_m;
  const double wall = Number(runs[0], "xi_L2_m");
  const double cycles = Number(runs[0], "expected");
  const double misses = Number(runs[0], "deadline_missed");
  std::printf(
      "wall mode, 400 Hz, %s: %g deadline misses over %g cycles, latency p50/p99/max %g/%g/%g "
      "us\n",
      vendor_flags.c_str(), misses, cycles, Number(runs[0], "latency_p50_us"),
      Number(runs[0], "latency_p99_us"), Number(runs[0], "latency_max_us"));
  // A hold after a measured pause over missed_limit periods is judged as a hold.
  const double host_late_us = Number(runs[0], "host_late_max_us");
  if (test::HoldExplainedByAMachinePause(runs[0], test::HoldAfter_s(config))) {
    EXPECT_LT(Number(runs[0], "safe_drop_m"), 1e-3) << runs[0];
    return;
  }
  EXPECT_NEAR(wall, lockstep, 0.25 * lockstep) << runs[0];
  EXPECT_LT(misses, 0.10 * cycles) << runs[0];  // whatever the machine did
  EXPECT_GT(Number(runs[0], "latency_p50_us"), 0.0);
  // Zero misses unless the machine itself paused long enough to cause one. The tightest slack
  // is joint_io's own: the answer to a JointState must arrive within 80 % of the period, i.e.
  // 0.8 h minus the loop latency (p50) after the JointState left. imp_run's stall probe (a
  // SCHED_FIFO 99 thread on each CPU, waking every 0.5 ms) sees a pause P as a wake-up at
  // least P - 0.5 ms late. So below that lateness no pause can explain a miss, and any miss is
  // the software's. On this 2-vCPU VM most runs see a longer pause (docs/qos.md).
  const double h_us = config.h_s * 1e6;
  const double quiet_us = 0.8 * h_us - 500.0 - Number(runs[0], "latency_p50_us");
  ASSERT_EQ(test::ParseJson(runs[0]).value("host_probe_realtime", false), true) << runs[0];
  if (host_late_us < quiet_us) {
    EXPECT_EQ(misses, 0) << "deadline misses though the machine never paused " << quiet_us
                         << " us: " << runs[0];
  } else {
    std::printf(
        "zero misses not judged: the machine paused (a real-time wake-up %.2f ms late, over the "
        "%.2f ms that no miss could come from)\n",
        host_late_us / 1e3, quiet_us / 1e3);
  }
}

TEST(Wall, PaperRateTaskCompletesAndTracksLikeLockstep) {
  ExpectWallRunTracksLockstepWithoutMisses("--vendor fastdds", 144);
}

TEST(Wall, PaperRateTaskOnCycloneCompletesAndTracksLikeLockstep) {
  ExpectWallRunTracksLockstepWithoutMisses("--vendor cyclone", 168);
}

TEST(Wall, ASilentWriterIsSeenAsMissedDeadlinesInDiagnostics) {
  // The force sensor is frozen for 0.2 s (80 periods) mid-run: the controller's Wrench reader
  // and own age check must count it.
  const CommandResult r =
      ImpRun("--vendor fastdds --law pd --clock wall --pause force_sensor@3:0.2", 145);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::vector<std::string> runs = JsonLines(r.out);
  ASSERT_EQ(runs.size(), 1u) << r.out;
  EXPECT_GE(Number(runs[0], "impedance_controller_deadline_missed"), 10.0) << runs[0];
}

TEST(Processes, BadConfigurationExitsWithFileKeyAndReason) {
  const std::string bad = ::testing::TempDir() + "/bad_system.yaml";
  const CommandResult copy =
      Execute("sed 's/    Kv: \\[60, 60\\]/    Kv: [1, 60]/' " IMP_DEFAULT_CONFIG " > " + bad);
  ASSERT_EQ(copy.status, 0);
  // The processes that load controller.gains: the controller and the plant (the composition).
  for (const char* process : {"imp_impedance_controller", "imp_plant"}) {
    const CommandResult r = Execute(std::string(IMP_BIN_DIR) + "/" + process +
                                    " --domain 146 --config " + bad + " --qos " IMP_DEFAULT_QOS);
    EXPECT_EQ(r.status, 2) << process << ": " << r.out;
    EXPECT_NE(r.out.find(bad + ":"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("controller.gains.Kv"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("eq. 33"), std::string::npos) << r.out;
  }
  const CommandResult flag =
      Execute(std::string(IMP_BIN_DIR) + "/imp_force_sensor --vendor opensplice");
  EXPECT_EQ(flag.status, 2);
  EXPECT_NE(flag.out.find("unknown vendor 'opensplice'"), std::string::npos) << flag.out;
  const CommandResult help = Execute(std::string(IMP_BIN_DIR) + "/imp_joint_io --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--vendor"), std::string::npos);
}

}  // namespace
}  // namespace imp

namespace imp {
namespace {

// Fault injection in wall mode, judged by the plant's ground truth: joint_io must enter its safe
// reaction within (missed_limit + 1) = 5 periods of the last command (the 2 h deadline plus two
// periods, plus the 80 % answer budget), the tool must not drop by 1 cm, and no torque may exceed
// Table 1.
void ExpectSafeStop(const std::string& fault, int domain, const std::string& reason) {
  const CommandResult r = RecordedFaultRun(fault, domain);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::vector<std::string> runs = JsonLines(r.out);
  ASSERT_EQ(runs.size(), 1u) << r.out;
  const std::string& j = runs[0];
  std::printf("%s: safe stop %.1f ms after the fault, drop %.2f mm, |tau| max %.1f / %.1f N·m\n",
              fault.c_str(), 1e3 * Number(j, "fault_safe_after_s"), 1e3 * Number(j, "fault_drop_m"),
              Number(j, "fault_tau_max_Nm", 0), Number(j, "fault_tau_max_Nm", 1));
  EXPECT_EQ(Number(j, "joint_io_mode"), 3.0) << j;  // safe-stop, and still so: no re-arm was sent
  EXPECT_NE(JsonText(j, "joint_io_reason").find(reason), std::string::npos) << j;
  EXPECT_GE(Number(j, "fault_safe_after_s"), 0.0) << j;
  EXPECT_LE(Number(j, "fault_safe_after_s"), 5 * 0.0025) << j;
  EXPECT_LT(Number(j, "fault_drop_m"), 0.01) << j;
  EXPECT_LE(Number(j, "fault_tau_max_Nm", 0), 150.0);
  EXPECT_LE(Number(j, "fault_tau_max_Nm", 1), 15.0);
  ExpectRecordingCompleteBeforeFault(j, r.out);
}

TEST(Faults, ControllerKilledInFreeMotion) {
  ExpectSafeStop("--kill impedance_controller@3", 147, "commands missed their deadline");
}

TEST(Faults, ControllerKilledInContact) {
  ExpectSafeStop("--kill impedance_controller@7", 148, "commands missed their deadline");
}

// Lockstep waits for the controller however long it takes (a slow machine is not a fault), so a
// killed controller is caught by its lost liveliness alone: the JointCommand writer's lease,
// shortened here to 0.5 s, expires and joint_io holds the arm. (With automatic liveliness Fast
// DDS 2.9 would never see it: the plant's writers kept it alive; the streams use manual_by_topic.)
TEST(Faults, ControllerKilledInLockstepIsCaughtByItsLiveliness) {
  const std::string qos = ::testing::TempDir() + "/qos_short_lease.yaml";
  ASSERT_EQ(Execute("sed 's/lease_s: 10.0/lease_s: 0.5/' " IMP_DEFAULT_QOS " > " + qos).status, 0);
  const CommandResult r =
      ImpRun("--vendor fastdds --law pd --qos " + qos + " --kill impedance_controller@2", 189);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::vector<std::string> runs = JsonLines(r.out);
  ASSERT_EQ(runs.size(), 1u) << r.out;
  const std::string& j = runs[0];
  std::printf("lockstep kill: %s, drop %.2f mm\n", JsonText(j, "joint_io_reason").c_str(),
              1e3 * Number(j, "fault_drop_m"));
  EXPECT_EQ(Number(j, "joint_io_mode"), 3.0) << j;
  EXPECT_NE(JsonText(j, "joint_io_reason").find("controller liveliness lost"), std::string::npos)
      << j;
  EXPECT_LT(Number(j, "fault_drop_m"), 0.01) << j;
  EXPECT_LE(Number(j, "fault_tau_max_Nm", 0), 150.0);
  EXPECT_LE(Number(j, "fault_tau_max_Nm", 1), 15.0);
}

TEST(Faults, ControllerFrozenFor50msDoesNotResumeWithoutRearm) {
  ExpectSafeStop("--pause impedance_controller@4:0.05", 149, "missed their deadline");
}

}  // namespace
}  // namespace imp

namespace imp {
namespace {

// A rogue publisher on imp/joint_command (imp_rogue) during a wall-mode run. Spoofed NaN or huge
// torques make joint_io refuse them and, sustained, hold the arm; stale or repeated sequence
// numbers are refused and counted while the real controller's answers are used.
std::string RogueDuringRun(const std::string& kind, int domain, std::string* run_json) {
  CommandResult run;
  std::thread system([&] { run = ImpRun("--vendor fastdds --law pd --clock wall", domain); });
  const CommandResult rogue = Execute(std::string(IMP_BIN_DIR) + "/imp_rogue --domain " +
                                      std::to_string(domain) + " --kind " + kind + " --count 40");
  system.join();
  EXPECT_EQ(run.status, 0) << run.out;
  EXPECT_EQ(rogue.status, 0) << rogue.out;
  const std::vector<std::string> runs = JsonLines(run.out);
  *run_json = runs.empty() ? "" : runs[0];
  const std::vector<std::string> report = JsonLines(rogue.out);
  return report.empty() ? "" : report[0];
}

// Every spoofed NaN or huge answer is refused, never applied: one that comes before the
// controller's (or while joint_io waits for the rogue, once it answered in time) refuses the
// cycle and, sustained, holds the arm for that reason; one that comes after the controller's was
// applied is refused late (counted) and the task goes on. Not a conflict either way.
TEST(Faults, RogueNaNAndHugeTorquesAreRefusedAndTheArmHeld) {
  for (const char* kind : {"nan", "huge"}) {
    std::string run;
    const std::string r = RogueDuringRun(kind, 151, &run);
    ASSERT_FALSE(r.empty()) << kind;
    std::printf("rogue %s: %s\n", kind, r.c_str());
    EXPECT_GE(Number(r, "joint_io_rejected"), 4.0) << r;
    EXPECT_EQ(Number(r, "joint_io_conflicting"), 0.0) << r;
    if (Number(r, "joint_io_mode") == 3.0) {
      EXPECT_NE(JsonText(r, "joint_io_reason")
                    .find(kind == std::string("nan") ? "non-finite" : "out of range"),
                std::string::npos)
          << r;
    }
    // Never applied: 1e6 N·m would have been saturated to 150 / 15 N·m.
    EXPECT_LT(Number(r, "tau_max_Nm", 0), 100.0) << r;
    EXPECT_LT(Number(r, "tau_max_Nm", 1), 10.0) << r;
  }
}

TEST(Faults, RogueStaleAndRepeatedCommandsAreRefusedWithoutStoppingTheTask) {
  const double lockstep =
      RunExperiment(LoadSystemConfig(IMP_DEFAULT_CONFIG), ParseLaw("pd")).xi_L2_m;
  for (const char* kind : {"old", "repeat"}) {
    std::string run;
    const std::string r = RogueDuringRun(kind, 152, &run);
    ASSERT_FALSE(r.empty()) << kind;
    std::printf("rogue %s: %s\n", kind, r.c_str());
    // Rogue answers that arrive while joint_io waits are refused and counted; those that arrive
    // after the real answer are never looked at.
    EXPECT_GE(Number(r, "joint_io_rejected"), 1.0) << r;
    EXPECT_LE(Number(r, "tau_max_Nm", 0), 150.0);
    EXPECT_LE(Number(r, "tau_max_Nm", 1), 15.0);
    // Never used: the rogue's torque (1, 0.1) N·m would drop the arm and no refusal reason may
    // stop it, while the rogue sends (its report) or after (the run's end). The extra
    // participant's load can still cause real deadline misses on this 2-vCPU machine, and then a
    // safe stop for that reason (docs/qos.md) is the right outcome; so is a hold for timing
    // after a measured pause of the machine (a CI run held at 7.1 s, after the rogue had ended).
    for (const std::string& j : {r, run}) {
      const std::string reason = JsonText(j, "joint_io_reason");
      EXPECT_EQ(reason.find("stale"), std::string::npos) << j;
      EXPECT_EQ(reason.find("sequence"), std::string::npos) << j;
      EXPECT_EQ(reason.find("source"), std::string::npos) << j;
    }
    const bool missed =
        JsonText(run, "joint_io_reason").find("missed their deadline") != std::string::npos;
    const double hold_after_s = test::HoldAfter_s(LoadSystemConfig(IMP_DEFAULT_CONFIG));
    if (!missed && !test::HoldExplainedByAMachinePause(run, hold_after_s)) {
      EXPECT_EQ(Number(run, "joint_io_mode"), 2.0) << run;  // still running on the real answers
      EXPECT_NEAR(Number(run, "xi_L2_m"), lockstep, 0.25 * lockstep) << run;
    }
    std::printf("run: xi_L2_m %g, joint_io deadline misses %g\n", Number(run, "xi_L2_m"),
                Number(run, "joint_io_deadline_missed"));
  }
}

}  // namespace
}  // namespace imp

namespace imp {
namespace {

constexpr double kH = 0.0025;  // timing.h_s of the shipped configuration

std::string ReadLog(const std::string& name) {
  const CommandResult r = Execute("cat '" + ::testing::TempDir() + "/pd_" + name + ".log'");
  return r.out;
}

// A fault judged by the plant's ground truth: `holder` enters its safe reaction within
// `bound_periods` of the fault's instant (the last JointState answered before it), for `reason`,
// which appears in its Diagnostics and its log; the tool drops < 1 cm; |τ| stays within Table 1;
// every other process ends normally (imp_run exits 0 only then).
std::string ExpectHeldBy(const std::string& fault, int domain, const std::string& holder,
                         const std::string& reason, double bound_periods) {
  const CommandResult r = RecordedFaultRun(fault, domain);
  EXPECT_EQ(r.status, 0) << r.out;
  const std::vector<std::string> runs = JsonLines(r.out);
  if (runs.size() != 1u) {
    ADD_FAILURE() << r.out;
    return "";
  }
  const std::string& j = runs[0];
  std::printf("%s: held by %s %.1f ms after the fault, drop %.2f mm, |tau| max %.1f / %.1f N·m\n",
              fault.c_str(), JsonText(j, "safe_by").c_str(), 1e3 * Number(j, "fault_safe_after_s"),
              1e3 * Number(j, "fault_drop_m"), Number(j, "fault_tau_max_Nm", 0),
              Number(j, "fault_tau_max_Nm", 1));
  EXPECT_EQ(JsonText(j, "safe_by"), holder) << j;
  const std::string key = holder == "joint_io" ? "joint_io" : "controller";
  const std::string why = JsonText(j, key + "_reason");
  EXPECT_NE(why.find(reason), std::string::npos) << j;
  EXPECT_NE(ReadLog(holder).find(why), std::string::npos) << "not in the log: " << why;
  EXPECT_GE(Number(j, "fault_safe_after_s"), 0.0) << j;
  EXPECT_LE(Number(j, "fault_safe_after_s"), bound_periods * kH) << j;
  EXPECT_LT(Number(j, "fault_drop_m"), 0.01) << j;
  EXPECT_LE(Number(j, "fault_tau_max_Nm", 0), 150.0);
  EXPECT_LE(Number(j, "fault_tau_max_Nm", 1), 15.0);
  ExpectRecordingCompleteBeforeFault(j, r.out);
  return j;
}

// A stale Wrench or setpoint is the controller's to catch: it holds the arm itself
// (τ = g(q) − D q̇) once the input is older than max_age_periods = 8 for event_limit = 3 cycles
// in a row, i.e. within 8 + 3 periods of the last sample, plus one for the fault's instant:
// 12 periods (30 ms). joint_io keeps running on the hold torques it is sent.
void ExpectControllerHold(const std::string& fault, int domain) {
  const std::string j =
      ExpectHeldBy(fault, domain, "impedance_controller", "stale Wrench or CartesianSetpoint", 12);
  EXPECT_EQ(Number(j, "controller_mode"), 3.0) << j;  // still held: no re-arm was sent
  // joint_io goes on applying the hold torques it is sent. On this loaded 2-vCPU VM a later
  // scheduling stall of the controller (4 periods) can make joint_io hold too: a second, safe
  // reaction that the test accepts only for that reason and only after the controller's.
  if (Number(j, "joint_io_mode") != 2.0) {
    EXPECT_EQ(Number(j, "joint_io_mode"), 3.0) << j;
    EXPECT_NE(JsonText(j, "joint_io_reason").find("commands missed their deadline"),
              std::string::npos)
        << j;
    std::printf("note: joint_io held later too: %s\n", JsonText(j, "joint_io_reason").c_str());
  }
}

TEST(Faults, ForceSensorKilledInFreeMotion) { ExpectControllerHold("--kill force_sensor@3", 181); }

TEST(Faults, ForceSensorKilledInContact) { ExpectControllerHold("--kill force_sensor@7", 182); }

TEST(Faults, TrajectoryGeneratorKilledInFreeMotion) {
  ExpectControllerHold("--kill trajectory_generator@3", 183);
}

TEST(Faults, TrajectoryGeneratorKilledInContact) {
  ExpectControllerHold("--kill trajectory_generator@7", 184);
}

// The t of a "safe stop at t=… s" reason; NaN if it has none.
double SafeStopT(const std::string& reason) {
  const size_t at = reason.find("t=");
  return at == std::string::npos ? NAN : std::strtod(reason.c_str() + at + 2, nullptr);
}

// joint_io frozen for 0.2 s (80 periods): no JointState and no torque command. The controller
// notices the JointState stream's silence (beyond max_age_periods + event_limit = 11, checked
// every period, plus one for the fault's instant: 13 periods) and reports it; the plant's
// amplifiers, which meanwhile
// ran on their last torque, brake on their command watchdog (plant.command_watchdog_s = 100 ms =
// 40 periods, + 2 for the fault's instant and the last command's).
TEST(Faults, JointIoFrozenIsReportedByTheControllerAndBrakedByTheAmplifiers) {
  const std::string j =
      ExpectHeldBy("--pause joint_io@3:0.2", 193, "impedance_controller", "JointState missing", 13);
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(Number(j, "controller_mode"), 3.0) << j;
  EXPECT_EQ(Number(j, "plant_mode"), 3.0) << j;
  const std::string braked = JsonText(j, "plant_reason");
  EXPECT_NE(braked.find("amplifier command watchdog"), std::string::npos) << j;
  const double brake_after_s = SafeStopT(braked) - Number(j, "fault_at_s");
  std::printf("amplifiers braked %.1f ms after the fault\n", 1e3 * brake_after_s);
  // Upper bound: the watchdog plus the fault's instant and the last command's. The brake's t is
  // the plant's own step count, the fault's joint_io's cycle count, which runs ahead by every
  // period the plant was late (seen: 2–3): hence only "well after the silence began" below.
  EXPECT_GE(brake_after_s, 0.08) << j;
  EXPECT_LE(brake_after_s, 0.1 + 2 * kH) << j;
}

// The plant killed (encoders and amplifiers gone, wall mode): joint_io sees no new device sample
// and holds after device_lost_periods = 8 (plus one for the fault's instant, one for the last
// sample's: 10 periods), publishing no JointState on the frozen positions; the controller,
// instead of acting on them, reports them missing and holds too (its 13 periods after that).
TEST(Faults, PlantKilledIsHeldByJointIoAndTheControllerStopsActing) {
  const std::string j = ExpectHeldBy("--kill plant@3", 194, "joint_io", "encoder stream lost", 10);
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(Number(j, "joint_io_mode"), 3.0) << j;
  EXPECT_EQ(Number(j, "controller_mode"), 3.0) << j;
  EXPECT_NE(JsonText(j, "controller_reason").find("JointState missing"), std::string::npos) << j;
  const double controller_after_s =
      SafeStopT(JsonText(j, "controller_reason")) - Number(j, "fault_at_s");
  std::printf("controller held %.1f ms after the fault\n", 1e3 * controller_after_s);
  EXPECT_LE(controller_after_s, (10 + 13) * kH) << j;  // joint_io's bound, then its own
}

// The plant killed in lockstep (encoders and amplifiers gone): joint_io used to wait for its
// next sample for ever. Now the device's silence on wall-clock time — no new sample within the
// periodic lease (shortened to 0.5 s here, 10 s by default) after a torque, before the task's
// last sample — is the encoder stream lost: joint_io holds, says so in Diagnostics and its log,
// and the run ends in order with the fault in the JSON.
TEST(Faults, PlantKilledInLockstepIsHeldByJointIoInsteadOfAHang) {
  const std::string qos = ::testing::TempDir() + "/qos_short_lease_plant.yaml";
  ASSERT_EQ(Execute("sed 's/lease_s: 10.0/lease_s: 0.5/' " IMP_DEFAULT_QOS " > " + qos).status, 0);
  const CommandResult r = ImpRun("--vendor fastdds --law pd --qos " + qos + " --kill plant@1", 71);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::vector<std::string> runs = JsonLines(r.out);
  ASSERT_EQ(runs.size(), 1u) << r.out;
  const std::string& j = runs[0];
  std::printf("lockstep plant kill: %s (safe by %s), drop %.2f mm\n",
              JsonText(j, "joint_io_reason").c_str(), JsonText(j, "safe_by").c_str(),
              1e3 * Number(j, "fault_drop_m"));
  EXPECT_EQ(JsonText(j, "safe_by"), "joint_io") << j;
  EXPECT_EQ(Number(j, "joint_io_mode"), 3.0) << j;
  const std::string why = JsonText(j, "joint_io_reason");
  EXPECT_NE(why.find("encoder stream lost"), std::string::npos) << j;
  const std::string log = ReadLog("joint_io");
  EXPECT_NE(log.find(why), std::string::npos) << log;
  EXPECT_NE(log.find("no new sample for 500 ms of wall time"), std::string::npos) << log;
  // Simulated times: the hold is stamped with the last sample's instant, which is the fault's
  // (seen: -4.4e-16 s, one rounding below it).
  EXPECT_GE(Number(j, "fault_safe_after_s"), -1e-9) << j;
  EXPECT_LT(Number(j, "fault_drop_m"), 0.01) << j;
}

// Largest ‖ξ‖ of the fault-free in-process run from t0 on: what "tracks again" is judged by.
double XiMaxFrom(double t0) {
  double xi_max = 0;
  RunExperiment(LoadSystemConfig(IMP_DEFAULT_CONFIG), ParseLaw("pd"), [&](const CycleRecord& c) {
    if (c.t_s >= t0) xi_max = std::max(xi_max, c.xi_m.norm());
  });
  return xi_max;
}

// The controller killed early in free motion and started again: joint_io holds the arm, keeps
// holding while the new controller's valid commands come in, and leaves the hold only on the
// explicit re-arm; then the arm tracks its task again.
TEST(Faults, ControllerRestartedAndRearmedTracksAgain) {
  const std::string j =
      ExpectHeldBy("--kill impedance_controller@1.5 --restart impedance_controller@1.6 --rearm 2.5",
                   185, "joint_io", "", 5);
  ASSERT_FALSE(j.empty());
  const double rearm = Number(j, "rearm_at_s"), rearmed = Number(j, "joint_io_rearmed_at_s");
  const double reference = XiMaxFrom(rearm + 1.5);
  std::printf(
      "re-arm sent at t = %.3f s, joint_io re-armed at %.3f s; max |xi| from 1.5 s after: "
      "%.2f mm (fault-free run %.2f mm)\n",
      rearm, rearmed, 1e3 * Number(j, "xi_max_after_rearm_m"), 1e3 * reference);
  EXPECT_EQ(Number(j, "joint_io_mode_before_rearm"), 3.0) << j;  // the new controller alone: no
  EXPECT_GE(rearmed, rearm - kH) << j;                           // resumption before the re-arm
  EXPECT_LE(rearmed, rearm + 0.5) << j;  // Diagnostics: joint_io polls commands at 10 Hz
  EXPECT_EQ(Number(j, "joint_io_mode"), 2.0) << j;
  EXPECT_NE(JsonText(j, "joint_io_reason").find("re-armed at t="), std::string::npos) << j;
  EXPECT_NE(ReadLog("joint_io").find("re-armed at t="), std::string::npos);
  EXPECT_GT(Number(j, "xi_max_after_rearm_m"), 0.0) << j;
  EXPECT_LE(Number(j, "xi_max_after_rearm_m"), 2 * reference + 0.002) << j;
}

// The attack of issue 13: a second writer answers JointStates in the controller's name with a
// command that passes every check (right source, sequence and stamp, within Table 1) but steps
// to the torque limits. joint_io applies neither answer to a JointState answered twice, names
// both writers, and holds after safety.missed_limit such cycles; the plant's truth shows the
// rogue's torque never reached the arm and the arm did not fall. Wall: the rogue runs above the
// controller (SCHED_FIFO 60 against 50) so that it often answers first; lockstep: the run ends.
void ExpectSecondAnswererRefused(const std::string& clock, int domain) {
  SCOPED_TRACE(clock);
  CommandResult run;
  std::thread system([&] { run = ImpRun("--vendor fastdds --law pd --clock " + clock, domain); });
  const CommandResult rogue = Execute(
      (clock == "wall" ? "chrt -f 60 " : "") + std::string(IMP_BIN_DIR) + "/imp_rogue --domain " +
      std::to_string(domain) + " --clock " + clock + " --kind step --count 100");
  system.join();
  EXPECT_EQ(run.status, 0) << run.out;
  ASSERT_EQ(rogue.status, 0) << rogue.out;
  const std::vector<std::string> report = JsonLines(rogue.out);
  ASSERT_EQ(report.size(), 1u) << rogue.out;
  const std::string& r = report[0];
  std::printf("rogue step (%s): %s\n", clock.c_str(), r.c_str());
  EXPECT_GE(Number(r, "joint_io_conflicting"), 1.0) << r;
  EXPECT_EQ(Number(r, "joint_io_mode"), 3.0) << r;
  EXPECT_NE(JsonText(r, "joint_io_reason").find("conflicting answers"), std::string::npos) << r;
  // Both writers named by GUID (the controller's and the rogue's).
  EXPECT_NE(JsonText(r, "joint_io_command_writers").find(' '), std::string::npos) << r;
  // The rogue's (-150, -15) N·m never reached the plant: the controller's torques near the
  // task's start and the hold's stay well inside Table 1; the arm neither fell nor swung.
  EXPECT_LT(Number(r, "tau_max_Nm", 0), 100.0) << r;
  EXPECT_LT(Number(r, "tau_max_Nm", 1), 10.0) << r;
  EXPECT_LT(Number(r, "ee_drop_m"), 0.01) << r;
  const std::string log = ReadLog("joint_io");
  EXPECT_NE(log.find("more than one JointCommand writer matched"), std::string::npos) << log;
  EXPECT_NE(log.find("neither applied"), std::string::npos) << log;
  const std::vector<std::string> runs = JsonLines(run.out);
  ASSERT_EQ(runs.size(), 1u) << run.out;
  EXPECT_GE(Number(runs[0], "conflicting_answers"), 1.0) << runs[0];
}

TEST(Faults, ASecondAnswererIsRefusedAndTheArmHeldWall) {
  ExpectSecondAnswererRefused("wall", 154);
}

TEST(Faults, ASecondAnswererIsRefusedAndTheArmHeldLockstep) {
  ExpectSecondAnswererRefused("lockstep", 155);
}

// The torque-rate limit acts on the controller's own commands: with limits below what the PD law
// asks for, the plant never sees a faster change than `joint_io.safety.max_torque_rate_Nm_s`
// (imp_rogue only watches the plant's truth).
TEST(Faults, TheTorqueRateLimitShapesTheControllersCommands) {
  const Vec2 limit(3000.0, 300.0);
  const std::string config = ::testing::TempDir() + "/rate_limited.yaml";
  ASSERT_EQ(Execute("sed 's/max_torque_rate_Nm_s: \\[60000.0, 2000.0\\]/max_torque_rate_Nm_s: "
                    "[3000.0, 300.0]/' " IMP_DEFAULT_CONFIG " > " +
                    config)
                .status,
            0);
  ASSERT_NE(test::ReadText(config).find("[3000.0, 300.0]"), std::string::npos);
  CommandResult run;
  std::thread system([&] {
    run = ImpRun(
        "--vendor fastdds --law pd --clock wall --qos " IMP_DEFAULT_QOS " --config " + config, 157);
  });
  const CommandResult watch =
      Execute(std::string(IMP_BIN_DIR) + "/imp_rogue --domain 157 --kind watch --count 2000");
  system.join();
  EXPECT_EQ(run.status, 0) << run.out;
  ASSERT_EQ(watch.status, 0) << watch.out;
  const std::vector<std::string> report = JsonLines(watch.out);
  ASSERT_EQ(report.size(), 1u) << watch.out;
  const std::string& r = report[0];
  std::printf("watch: %s\n", r.c_str());
  EXPECT_GE(Number(r, "joint_io_rate_limited"), 1.0) << r;
  EXPECT_EQ(Number(r, "joint_io_conflicting"), 0.0) << r;
  EXPECT_EQ(JsonText(r, "joint_io_command_writers"), "") << "a watcher writes nothing";
  for (int i = 0; i < 2; ++i) {
    EXPECT_LE(Number(r, "tau_rate_max_Nm_s", i), limit(i) * (1 + 1e-6)) << r;
    EXPECT_GT(Number(r, "tau_rate_max_Nm_s", i), 0.5 * limit(i)) << "the limit never acted: " << r;
  }
  EXPECT_NE(ReadLog("joint_io").find("torque rate-limited"), std::string::npos);
}

// A host pause (imp_host_stall: a SCHED_FIFO 99 busy thread on every CPU for 30 ms at t = 3 s,
// the 29.5 ms pause once seen in CI) freezes every process alike. Afterwards the loop is back on
// time: joint_io's clock counts the periods the pause covered as skipped ticks (about T / h =
// 12) and replays none, nobody mistakes the pause for a silent peer (each process's ages are
// counted from its own resumption, CycleDriver::paused_until_ns), the task ends normally and the
// arm tracks like a run without the pause (the plant's ground truth: ‖ξ‖L2, no drop).
void ExpectHostPauseRecovered(const std::string& vendor, int domain) {
  constexpr double kPauseMs = 30;
  const CommandResult r =
      ImpRun(vendor + " --law pd --clock wall --at '3:" IMP_HOST_STALL_EXE " --ms " +
                 std::to_string(kPauseMs) + "'",
             domain);
  ASSERT_EQ(r.status, 0) << r.out;
  std::string j;
  for (const std::string& line : JsonLines(r.out)) {
    if (line.find("\"deadline_missed\"") != std::string::npos) j = line;
  }
  ASSERT_FALSE(j.empty()) << r.out;
  const std::size_t at = r.out.find("imp_run: at ");
  ASSERT_NE(at, std::string::npos) << "the pause was not made: " << r.out;
  std::printf("%s\n", r.out.substr(at, r.out.find('\n', at) - at).c_str());
  // A much longer pause of the machine itself (seen on this loaded VM: 207 ms) may rightly end
  // in a hold: the arm ran open-loop all that time. Then only the counting is judged.
  const double host_late_ms = Number(j, "host_late_max_us") / 1e3;
  if (host_late_ms < 1.5 * kPauseMs + 5) {
    EXPECT_EQ(JsonText(j, "safe_by"), "") << "a host pause is not a fault: " << j;
  } else {
    std::printf("holding not judged: the machine itself paused %.1f ms\n", host_late_ms);
  }
  const double skipped = Number(j, "joint_io_overruns");
  const double pause_periods = kPauseMs * 1e-3 / kH;
  std::printf(
      "%s: host pause of %.0f ms (%.0f periods): %g ticks skipped by joint_io, %g "
      "commands missed, %g deadline misses in all\n",
      vendor.c_str(), kPauseMs, pause_periods, skipped, Number(j, "joint_io_deadline_missed"),
      Number(j, "deadline_missed"));
  EXPECT_GE(skipped, pause_periods - 2) << j;  // the pause's periods are counted, not hidden
  // Every miss is timed, and those of the pause are put down to it: none the attribution leaves
  // unexplained falls within the pause or the 50 ms after it (misses elsewhere, on this VM's
  // own pauses, may be either).
  EXPECT_EQ(Number(j, "misses_untimed"), 0.0) << j;
  EXPECT_EQ(Number(j, "misses_timed"), Number(j, "deadline_missed")) << j;
  EXPECT_GE(Number(j, "misses_explained"), 1.0) << "the pause caused no explained miss: " << j;
  const double pause_at_s = std::stod(r.out.substr(at + std::string("imp_run: at ").size()));
  for (int i = 0; i < static_cast<int>(Number(j, "misses_unexplained")) && i < 20; ++i) {
    const double t = Number(j, "misses_unexplained_first_s", i);
    EXPECT_FALSE(t >= pause_at_s && t <= pause_at_s + kPauseMs * 1e-3 + 0.05)
        << "a miss at " << t << " s, during the pause at " << pause_at_s
        << " s, unexplained: " << j;
  }
  EXPECT_LT(Number(j, "joint_io_deadline_missed"), 0.10 * Number(j, "expected")) << j;
  if (host_late_ms < 1.5 * kPauseMs + 5) {
    const double lockstep =
        RunExperiment(LoadSystemConfig(IMP_DEFAULT_CONFIG), ParseLaw("pd")).xi_L2_m;
    EXPECT_NEAR(Number(j, "xi_L2_m"), lockstep, 0.25 * lockstep) << j;
    EXPECT_LT(Number(j, "fault_drop_m"), 1e-3) << j;
  }
}

TEST(Stalls, AHostPauseOf30msIsCountedAndTheLoopRecoversFastDds) {
  ExpectHostPauseRecovered("--vendor fastdds", 46);
}

TEST(Stalls, AHostPauseOf30msIsCountedAndTheLoopRecoversCyclone) {
  ExpectHostPauseRecovered("--vendor cyclone", 47);
}

}  // namespace
}  // namespace imp
