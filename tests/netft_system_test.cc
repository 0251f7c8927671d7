// The simulated rig through the real F/T driver: imp_run --device netft starts imp_netft_emulator
// (an ATI Net F/T box on UDP port 49152 of loopback, serving the plant's wrench) and
// force_sensor reads it over RDT. The paper's experiment must track as through the `sim`
// device; each of the box's faults must be counted in force_sensor's Diagnostics (and broken
// down in its log), and where a fault takes the force feedback away, the controller's reaction
// is judged by the plant's ground truth. Wall clock (the box streams in real time).

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "experiment/experiment.h"
#include "support/device_run.h"
#include "support/machine_pause.h"

namespace imp {
namespace {

using test::CommandResult;
using test::Execute;

const test::DeviceRuns kRuns("netft", "--device netft");

using test::RunNumber;

// The count `key=N` in the summary line of force_sensor's log ("Net F/T at …: samples=…").
double DeviceCount(const std::string& log, const std::string& key) {
  return test::SummaryCount(log, "Net F/T at ", key);
}

// … and of the emulator's ("requests=…").
double BoxCount(const std::string& log, const std::string& key) {
  return test::SummaryCount(log, "requests=", key);
}

// One short run with the box's `faults` (from `at_s` on, if >= 0); its JSON line.
std::string FaultRun(const std::string& faults, int domain, double at_s = -1) {
  return kRuns.FaultRun("--emulator \"" + faults + "\"", domain, at_s);
}

TEST(NetFt, PaperExperimentInWallTimeTracksLikeTheSimDevice) {
  const CommandResult r = kRuns.Run("", 190);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto runs = test::JsonLines(r.out);
  ASSERT_EQ(runs.size(), 1u) << r.out;
  // The sim device in wall time tracks the lockstep reproduction within 25 % (system_test's
  // Wall tests); through the Net F/T driver it must too.
  // A hold after a measured pause over missed_limit periods is judged as a hold (CI of
  // 2026-12-22: a 100 ms pause of the whole machine, every miss explained).
  const SystemConfig config = LoadSystemConfig(IMP_DEFAULT_CONFIG);
  if (test::HoldExplainedByAMachinePause(runs[0], test::HoldAfter_s(config))) {
    EXPECT_LT(RunNumber(runs[0], "safe_drop_m"), 0.01) << runs[0];
    return;
  }
  const double lockstep = RunExperiment(config, ParseLaw("pd")).xi_L2_m;
  const double netft = RunNumber(runs[0], "xi_L2_m");
  std::printf("xi_L2: netft (wall) %.6f m, lockstep reproduction %.6f m (%+.1f %%)\n", netft,
              lockstep, 100 * (netft / lockstep - 1));
  EXPECT_NEAR(netft, lockstep, 0.25 * lockstep);
  EXPECT_EQ(RunNumber(runs[0], "controller_mode"), 2.0) << runs[0];  // never held
  const std::string log = kRuns.ReadLog(190, "force_sensor");
  EXPECT_GT(DeviceCount(log, "samples"), 3000.0);
  EXPECT_EQ(DeviceCount(log, "restarts"), 0.0);
  EXPECT_NE(kRuns.ReadLog(190, "netft_emulator").find("requests="), std::string::npos);
}

TEST(NetFt, LostDuplicatedAndReorderedDatagramsAreCountedAndTheTaskGoesOn) {
  const std::string j = FaultRun("--drop 5 --duplicate 5 --reorder 5 --seed 7", 191);
  const std::string log = kRuns.ReadLog(191, "force_sensor"),
                    box = kRuns.ReadLog(191, "netft_emulator");
  const double lost = DeviceCount(log, "lost"), duplicated = DeviceCount(log, "duplicated"),
               reordered = DeviceCount(log, "reordered");
  std::printf(
      "driver: lost %g, duplicated %g, reordered %g; box: dropped %g, duplicated %g, "
      "reordered %g; Diagnostics: deadline_missed %g, samples_rejected %g\n",
      lost, duplicated, reordered, BoxCount(box, "dropped"), BoxCount(box, "duplicated"),
      BoxCount(box, "reordered"), RunNumber(j, "force_sensor_deadline_missed"),
      RunNumber(j, "force_sensor_samples_rejected"));
  // What the driver saw is what the box did (the box streams a little longer: it stops last).
  // A record the box held back that had not arrived when the driver stopped is a gap the driver
  // counts as lost and the box as reordered (seen once in CI: lost 44, dropped 43).
  EXPECT_GT(lost, 10.0);
  EXPECT_GT(reordered, 10.0);
  EXPECT_LE(reordered, BoxCount(box, "reordered"));
  EXPECT_LE(lost, BoxCount(box, "dropped") + (BoxCount(box, "reordered") - reordered));
  EXPECT_GT(duplicated, 10.0);
  EXPECT_LE(duplicated, BoxCount(box, "duplicated"));
  // Diagnostics freeze at the end of the task, before the last records: 2 s at 5 % each.
  EXPECT_GE(RunNumber(j, "force_sensor_deadline_missed"), 10.0) << j;
  EXPECT_GE(RunNumber(j, "force_sensor_samples_rejected"), 20.0) << j;
  // One period without a new sample is held over (stale_after_ms 10): no safe stop.
  EXPECT_EQ(RunNumber(j, "controller_mode"), 2.0) << j;
}

// The force feedback was taken away at the fault's instant: the controller holds the arm
// (τ = g(q) − D q̇) for `reason` within `bound_periods` of it (imp_run's judge: the last
// JointState answered before the instant), judged by the plant's ground truth.
void ExpectControllerHeld(const std::string& j, const std::string& reason, double bound_periods) {
  test::ExpectHeldByGroundTruth(j, "impedance_controller", "controller_reason", reason,
                                bound_periods);
}

// A silent box: after stale_after_ms (10 ms, 4 periods) force_sensor withholds the Wrench; the
// controller's age check (8 periods) and event limit (3) follow, plus one for the fault's
// instant and one for the box's time base (the plant's first sample, a period after the run
// command): 4 + 8 + 3 + 1 + 1 = 17 periods.
constexpr double kStaleBoundPeriods = 17;

TEST(NetFt, AStalledBoxIsStaleAndTheControllerHoldsTheArm) {
  const std::string j = FaultRun("--stall 200@1.0", 192, 1.0);
  ExpectControllerHeld(j, "stale Wrench", kStaleBoundPeriods);
  const std::string log = kRuns.ReadLog(192, "force_sensor");
  EXPECT_NE(log.find("stale, Wrench withheld"), std::string::npos) << log;
  EXPECT_GE(RunNumber(j, "force_sensor_deadline_missed"), 60.0) << j;  // 200 ms = 80 periods
  EXPECT_EQ(DeviceCount(log, "restarts"), 0.0);
}

TEST(NetFt, AStatusErrorBitMakesTheBoxUnusableAndTheControllerHolds) {
  const std::string j = FaultRun("--error-bit 0x80000000@1.0:100", 193, 1.0);
  ExpectControllerHeld(j, "stale Wrench", kStaleBoundPeriods);
  const std::string log = kRuns.ReadLog(193, "force_sensor");
  EXPECT_GE(DeviceCount(log, "status_errors"), 35.0);  // 100 ms = 40 records
  EXPECT_GE(RunNumber(j, "force_sensor_samples_rejected"), 35.0) << j;
}

TEST(NetFt, ASaturatedSensorIsOutOfRangeAndTheControllerHolds) {
  const std::string j = FaultRun("--saturate 1.0:50", 194, 1.0);
  // The controller refuses out-of-range readings and holds after event_limit = 3 of them: plus
  // force_sensor's period, the instant and the box's time base, 6 periods.
  ExpectControllerHeld(j, "beyond the sensor's range", 6);
  EXPECT_GE(RunNumber(j, "force_sensor_samples_rejected"), 15.0) << j;  // 50 ms = 20 periods
}

TEST(NetFt, ARebootingBoxIsAskedAgainAndItsRestartCounted) {
  const std::string j = FaultRun("--restart 1.0:100", 195, 1.0);
  ExpectControllerHeld(j, "stale Wrench", kStaleBoundPeriods);
  const std::string log = kRuns.ReadLog(195, "force_sensor");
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
