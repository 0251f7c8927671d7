// The simulated rig through the real F/T driver: imp_run --device netft starts imp_netft_emulator
// (an ATI Net F/T box on UDP port 49152 of loopback, serving the plant's wrench) and
// force_sensor reads it over RDT. The paper's experiment must track as through the `sim`
// device; each of the box's faults must be counted in force_sensor's Diagnostics (and broken
// down in its log), and where a fault takes the force feedback away, the controller's reaction
// is judged by the plant's ground truth. Wall clock (the box streams in real time).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>

#include "experiment/experiment.h"
#include "support/command.h"

namespace imp {
namespace {

using test::CommandResult;
using test::Execute;

std::string Logs(int domain) { return ::testing::TempDir() + "/netft_" + std::to_string(domain); }

CommandResult ImpRun(const std::string& args, int domain) {
  Execute("mkdir -p " + Logs(domain));
  return Execute(std::string(IMP_RUN_EXE) + " --json --clock wall --law pd --vendor fastdds " +
                 "--device netft --logs " + Logs(domain) + " --domain " + std::to_string(domain) +
                 " " + args);
}

double Number(const std::string& json, const std::string& key) {
  const double v = test::JsonNumber(json, key);
  if (std::isnan(v)) ADD_FAILURE() << "no " << key << " in " << json;
  return v;
}

std::string ReadLog(int domain, const std::string& name) {
  std::ifstream in(Logs(domain) + "/pd_" + name + ".log");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The count `key=N` in the summary line of `log` that `line` starts ("Net F/T at …: samples=…"
// in force_sensor's, "requests=…" in the emulator's).
double Count(const std::string& log, const std::string& line, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(log, m, std::regex(line + "[^\n]* " + key + "=([0-9]+)"))) {
    ADD_FAILURE() << "no " << key << " in the summary of:\n" << log;
    return -1;
  }
  return std::stod(m[1]);
}

double DeviceCount(const std::string& log, const std::string& key) {
  return Count(log, "Net F/T at ", key);
}

// The shipped configuration with a task of `duration_s` (the faults happen in its first second).
std::string ShortConfig(double duration_s) {
  std::ifstream in(IMP_DEFAULT_CONFIG);
  std::string text(std::istreambuf_iterator<char>(in), {});
  text = std::regex_replace(text, std::regex("duration_s: [0-9.]+"),
                            "duration_s: " + std::to_string(duration_s));
  const std::string path = ::testing::TempDir() + "/netft_short.yaml";
  std::ofstream(path) << text;
  return path + " --qos " + IMP_DEFAULT_QOS;
}

// One short run with the box's `faults`; its JSON line (empty on failure). `at_s` >= 0: the
// instant the faults start (seconds since the run command, the box's time base), marked for
// imp_run's judge by a no-op --at.
std::string FaultRun(const std::string& faults, int domain, double at_s = -1) {
  const std::string marker = at_s >= 0 ? " --at " + std::to_string(at_s) + ":true" : "";
  const CommandResult r =
      ImpRun("--config " + ShortConfig(2.0) + " --emulator \"" + faults + "\"" + marker, domain);
  EXPECT_EQ(r.status, 0) << r.out;
  const auto runs = test::JsonLines(r.out);
  if (runs.size() != 1u) {
    ADD_FAILURE() << r.out;
    return "";
  }
  return runs[0];
}

TEST(NetFt, PaperExperimentInWallTimeTracksLikeTheSimDevice) {
  const CommandResult r = ImpRun("", 190);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto runs = test::JsonLines(r.out);
  ASSERT_EQ(runs.size(), 1u) << r.out;
  // The sim device in wall time tracks the lockstep reproduction within 25 % (system_test's
  // Wall tests); through the Net F/T driver it must too.
  const double lockstep =
      RunExperiment(LoadSystemConfig(IMP_DEFAULT_CONFIG), ParseLaw("pd")).xi_L2_m;
  const double netft = Number(runs[0], "xi_L2_m");
  std::printf("xi_L2: netft (wall) %.6f m, lockstep reproduction %.6f m (%+.1f %%)\n", netft,
              lockstep, 100 * (netft / lockstep - 1));
  EXPECT_NEAR(netft, lockstep, 0.25 * lockstep);
  EXPECT_EQ(Number(runs[0], "controller_mode"), 2.0) << runs[0];  // never held
  const std::string log = ReadLog(190, "force_sensor");
  EXPECT_GT(DeviceCount(log, "samples"), 3000.0);
  EXPECT_EQ(DeviceCount(log, "restarts"), 0.0);
  EXPECT_NE(ReadLog(190, "netft_emulator").find("requests="), std::string::npos);
}

TEST(NetFt, LostDuplicatedAndReorderedDatagramsAreCountedAndTheTaskGoesOn) {
  const std::string j = FaultRun("--drop 5 --duplicate 5 --reorder 5 --seed 7", 191);
  const std::string log = ReadLog(191, "force_sensor"), box = ReadLog(191, "netft_emulator");
  const double lost = DeviceCount(log, "lost"), duplicated = DeviceCount(log, "duplicated"),
               reordered = DeviceCount(log, "reordered");
  std::printf(
      "driver: lost %g, duplicated %g, reordered %g; box: dropped %g, duplicated %g, "
      "reordered %g; Diagnostics: deadline_missed %g, samples_rejected %g\n",
      lost, duplicated, reordered, Count(box, "requests=", "dropped"),
      Count(box, "requests=", "duplicated"), Count(box, "requests=", "reordered"),
      Number(j, "force_sensor_deadline_missed"), Number(j, "force_sensor_samples_rejected"));
  // What the driver saw is what the box did (the box streams a little longer: it stops last).
  EXPECT_GT(lost, 10.0);
  EXPECT_LE(lost, Count(box, "requests=", "dropped"));
  EXPECT_GT(duplicated, 10.0);
  EXPECT_LE(duplicated, Count(box, "requests=", "duplicated"));
  EXPECT_GT(reordered, 10.0);
  EXPECT_LE(reordered, Count(box, "requests=", "reordered"));
  // Diagnostics freeze at the end of the task, before the last records: 2 s at 5 % each.
  EXPECT_GE(Number(j, "force_sensor_deadline_missed"), 10.0) << j;
  EXPECT_GE(Number(j, "force_sensor_samples_rejected"), 20.0) << j;
  // One period without a new sample is held over (stale_after_ms 10): no safe stop.
  EXPECT_EQ(Number(j, "controller_mode"), 2.0) << j;
}

// The force feedback was taken away at the fault's instant: the controller holds the arm
// (τ = g(q) − D q̇) for `reason` within `bound_periods` of it (imp_run's judge: the last
// JointState answered before the instant), judged by the plant's ground truth: the tool drops
// < 1 cm, |τ| within Table 1.
void ExpectControllerHeld(const std::string& j, const std::string& reason, double bound_periods) {
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(test::JsonText(j, "safe_by"), "impedance_controller") << j;
  EXPECT_NE(test::JsonText(j, "controller_reason").find(reason), std::string::npos) << j;
  const double after_s = Number(j, "fault_safe_after_s");
  std::printf("held %.1f ms after the fault, drop %.2f mm, |tau| max %.1f / %.1f N·m\n",
              1e3 * after_s, 1e3 * Number(j, "fault_drop_m"),
              test::JsonNumber(j, "fault_tau_max_Nm", 0),
              test::JsonNumber(j, "fault_tau_max_Nm", 1));
  // imp_run carries out its plan at 50 Hz, so its marker starts up to 20 ms after the box's
  // fault began: the reaction may appear to come that much early (and the bound is that much
  // looser than it reads).
  EXPECT_GE(after_s, -0.020) << j;
  EXPECT_LE(after_s, bound_periods * 0.0025) << j;
  EXPECT_LT(Number(j, "fault_drop_m"), 0.01) << j;
  EXPECT_LE(test::JsonNumber(j, "fault_tau_max_Nm", 0), 150.0);
  EXPECT_LE(test::JsonNumber(j, "fault_tau_max_Nm", 1), 15.0);
}

// A silent box: after stale_after_ms (10 ms, 4 periods) force_sensor withholds the Wrench; the
// controller's age check (8 periods) and event limit (3) follow, plus one for the fault's
// instant and one for the box's time base (the plant's first sample, a period after the run
// command): 4 + 8 + 3 + 1 + 1 = 17 periods.
constexpr double kStaleBoundPeriods = 17;

TEST(NetFt, AStalledBoxIsStaleAndTheControllerHoldsTheArm) {
  const std::string j = FaultRun("--stall 200@1.0", 192, 1.0);
  ExpectControllerHeld(j, "stale Wrench", kStaleBoundPeriods);
  const std::string log = ReadLog(192, "force_sensor");
  EXPECT_NE(log.find("stale, Wrench withheld"), std::string::npos) << log;
  EXPECT_GE(Number(j, "force_sensor_deadline_missed"), 60.0) << j;  // 200 ms = 80 periods
  EXPECT_EQ(DeviceCount(log, "restarts"), 0.0);
}

TEST(NetFt, AStatusErrorBitMakesTheBoxUnusableAndTheControllerHolds) {
  const std::string j = FaultRun("--error-bit 0x80000000@1.0:100", 193, 1.0);
  ExpectControllerHeld(j, "stale Wrench", kStaleBoundPeriods);
  const std::string log = ReadLog(193, "force_sensor");
  EXPECT_GE(DeviceCount(log, "status_errors"), 35.0);  // 100 ms = 40 records
  EXPECT_GE(Number(j, "force_sensor_samples_rejected"), 35.0) << j;
}

TEST(NetFt, ASaturatedSensorIsOutOfRangeAndTheControllerHolds) {
  const std::string j = FaultRun("--saturate 1.0:50", 194, 1.0);
  // The controller refuses out-of-range readings and holds after event_limit = 3 of them: plus
  // force_sensor's period, the instant and the box's time base, 6 periods.
  ExpectControllerHeld(j, "beyond the sensor's range", 6);
  EXPECT_GE(Number(j, "force_sensor_samples_rejected"), 15.0) << j;  // 50 ms = 20 periods
}

TEST(NetFt, ARebootingBoxIsAskedAgainAndItsRestartCounted) {
  const std::string j = FaultRun("--restart 1.0:100", 195, 1.0);
  ExpectControllerHeld(j, "stale Wrench", kStaleBoundPeriods);
  const std::string log = ReadLog(195, "force_sensor");
  EXPECT_EQ(DeviceCount(log, "restarts"), 1.0) << log;
  EXPECT_NE(log.find("restarted (its sequence went back)"), std::string::npos) << log;
  EXPECT_NE(log.find("streaming again"), std::string::npos) << log;
}

TEST(NetFt, LockstepIsRefusedAsAConfigurationError) {
  const CommandResult r = Execute(std::string(IMP_BIN_DIR) +
                                  "/imp_force_sensor --device netft --clock lockstep --domain 196");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--clock wall"), std::string::npos) << r.out;
  const CommandResult run = Execute(std::string(IMP_RUN_EXE) + " --device netft");
  EXPECT_EQ(run.status, 2) << run.out;
  EXPECT_NE(run.out.find("--device netft"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace imp
