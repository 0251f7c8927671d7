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

// The count `key=N` in force_sensor's device summary line ("Net F/T at …: samples=… lost=…").
double DeviceCount(const std::string& log, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(log, m, std::regex("Net F/T at [^\n]* " + key + "=([0-9]+)"))) {
    ADD_FAILURE() << "no " << key << " in the device summary of:\n" << log;
    return -1;
  }
  return std::stod(m[1]);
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

// One short run with the box's `faults`; its JSON line (empty on failure).
std::string FaultRun(const std::string& faults, int domain) {
  const CommandResult r =
      ImpRun("--config " + ShortConfig(2.0) + " --emulator \"" + faults + "\"", domain);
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
  const double lockstep = RunExperiment(LoadSystemConfig(IMP_DEFAULT_CONFIG), Law::kPd).xi_L2_m;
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
  const std::string log = ReadLog(191, "force_sensor");
  const double lost = DeviceCount(log, "lost"), duplicated = DeviceCount(log, "duplicated"),
               reordered = DeviceCount(log, "reordered");
  std::printf(
      "lost %g, duplicated %g, reordered %g; Diagnostics: deadline_missed %g, "
      "samples_rejected %g\n",
      lost, duplicated, reordered, Number(j, "force_sensor_deadline_missed"),
      Number(j, "force_sensor_samples_rejected"));
  EXPECT_GT(lost, 5.0);
  EXPECT_GT(duplicated, 5.0);
  EXPECT_GT(reordered, 5.0);
  EXPECT_GE(Number(j, "force_sensor_deadline_missed"), lost);
  EXPECT_GE(Number(j, "force_sensor_samples_rejected"), duplicated + reordered);
  // One period without a new sample is held over (stale_after_ms 10): no safe stop.
  EXPECT_EQ(Number(j, "controller_mode"), 2.0) << j;
  EXPECT_EQ(Number(j, "joint_io_mode"), 2.0) << j;
}

// The plant time of the controller's "safe stop at t=… s: …", -1 if none.
double SafeStopAt(const std::string& json) {
  std::smatch m;
  const std::string reason = test::JsonText(json, "controller_reason");
  if (!std::regex_search(reason, m, std::regex("safe stop at t=([0-9.]+) s"))) return -1;
  return std::stod(m[1]);
}

// The force feedback was taken away at plant time `at_s`: the controller holds the arm
// (τ = g(q) − D q̇) for `reason` within `bound_periods`, judged by the plant's ground truth: the
// tool drops < 1 cm, |τ| within Table 1.
void ExpectControllerHeld(const std::string& j, double at_s, const std::string& reason,
                          double bound_periods) {
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(test::JsonText(j, "safe_by"), "impedance_controller") << j;
  EXPECT_NE(test::JsonText(j, "controller_reason").find(reason), std::string::npos) << j;
  const double after_s = SafeStopAt(j) - at_s;
  std::printf("held %.1f ms after the fault, drop %.2f mm, |tau| max %.1f / %.1f N·m\n",
              1e3 * after_s, 1e3 * Number(j, "safe_drop_m"),
              test::JsonNumber(j, "truth_tau_max_Nm", 0),
              test::JsonNumber(j, "truth_tau_max_Nm", 1));
  EXPECT_GE(after_s, 0.0) << j;
  EXPECT_LE(after_s, bound_periods * 0.0025) << j;
  EXPECT_LT(Number(j, "safe_drop_m"), 0.01) << j;
  EXPECT_LE(test::JsonNumber(j, "truth_tau_max_Nm", 0), 150.0);
  EXPECT_LE(test::JsonNumber(j, "truth_tau_max_Nm", 1), 15.0);
}

// A silent box: after stale_after_ms (10 ms, 4 periods) force_sensor withholds the Wrench; the
// controller's age check (8 periods) and event limit (3) follow: 4 + 8 + 3 + 1 = 16 periods.
constexpr double kStaleBoundPeriods = 16;

TEST(NetFt, AStalledBoxIsStaleAndTheControllerHoldsTheArm) {
  const std::string j = FaultRun("--stall 200@1.0", 192);
  ExpectControllerHeld(j, 1.0, "stale Wrench", kStaleBoundPeriods);
  const std::string log = ReadLog(192, "force_sensor");
  EXPECT_NE(log.find("stale, Wrench withheld"), std::string::npos) << log;
  EXPECT_GE(Number(j, "force_sensor_deadline_missed"), 60.0) << j;  // 200 ms = 80 periods
  EXPECT_EQ(DeviceCount(log, "restarts"), 0.0);
}

TEST(NetFt, AStatusErrorBitMakesTheBoxUnusableAndTheControllerHolds) {
  const std::string j = FaultRun("--error-bit 0x80000000@1.0:100", 193);
  ExpectControllerHeld(j, 1.0, "stale Wrench", kStaleBoundPeriods);
  const std::string log = ReadLog(193, "force_sensor");
  EXPECT_GE(DeviceCount(log, "status_errors"), 35.0);  // 100 ms = 40 records
  EXPECT_GE(Number(j, "force_sensor_samples_rejected"), 35.0) << j;
}

TEST(NetFt, ASaturatedSensorIsOutOfRangeAndTheControllerHolds) {
  const std::string j = FaultRun("--saturate 1.0:50", 194);
  // The controller refuses the first out-of-range reading and holds after event_limit = 3.
  ExpectControllerHeld(j, 1.0, "beyond the sensor's range", 6);
  EXPECT_GE(Number(j, "force_sensor_samples_rejected"), 15.0) << j;  // 50 ms = 20 periods
}

TEST(NetFt, ARebootingBoxIsAskedAgainAndItsRestartCounted) {
  const std::string j = FaultRun("--restart 1.0:100", 195);
  ExpectControllerHeld(j, 1.0, "stale Wrench", kStaleBoundPeriods);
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
