// joint_io through a joint device plug-in: the simulated rig over the UDP process image
// (imp_run --joint-device udp_image starts imp_udp_image_emulator, an I/O box on UDP port
// 34980 of loopback serving the plant's encoders and amplifiers, and joint_io loads
// libimp_joint_device_udp_image.so). The paper's experiment must track as through the plant
// device; a fault the box reports must end in joint_io's hold, judged by the plant's ground
// truth; a plug-in that is refused stops joint_io before it touches DDS (exit 2). Wall clock.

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
using test::RunNumber;

const test::DeviceRuns kRuns("udp_image", "--joint-device udp_image");

// The count `key=N` in the driver's summary line of joint_io's log.
double DriverCount(const std::string& log, const std::string& key) {
  return test::SummaryCount(log, "UDP process image at ", key);
}

// … and of the box's ("samples=…").
double BoxCount(const std::string& log, const std::string& key) {
  return test::SummaryCount(log, "samples=", key);
}

// One short run with the box's `faults` (from `at_s` on, if >= 0) and imp_run's `more`
// options; its JSON line.
std::string FaultRun(const std::string& faults, int domain, double at_s = -1,
                     const std::string& more = "", double duration_s = 2.0) {
  return kRuns.FaultRun("--joint-emulator \"" + faults + "\" " + more, domain, at_s, duration_s);
}

TEST(UdpImage, PaperExperimentInWallTimeTracksLikeThePlantDevice) {
  const CommandResult r = kRuns.Run("", 200);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto runs = test::JsonLines(r.out);
  ASSERT_EQ(runs.size(), 1u) << r.out;
  // The plant device in wall time tracks the lockstep reproduction within 25 % (system_test's
  // Wall tests); through the plug-in and the box it must too.
  const SystemConfig config = LoadSystemConfig(IMP_DEFAULT_CONFIG);
  if (test::HoldExplainedByAMachinePause(runs[0], test::HoldAfter_s(config))) {
    EXPECT_LT(RunNumber(runs[0], "safe_drop_m"), 0.01) << runs[0];
    return;
  }
  const double lockstep = RunExperiment(config, ParseLaw("pd")).xi_L2_m;
  const double udp = RunNumber(runs[0], "xi_L2_m");
  std::printf("xi_L2: udp_image (wall) %.6f m, lockstep reproduction %.6f m (%+.1f %%)\n", udp,
              lockstep, 100 * (udp / lockstep - 1));
  EXPECT_NEAR(udp, lockstep, 0.25 * lockstep) << runs[0];
  EXPECT_EQ(RunNumber(runs[0], "joint_io_mode"), 2.0) << runs[0];  // never held
  EXPECT_EQ(RunNumber(runs[0], "controller_mode"), 2.0) << runs[0];
  const std::string log = kRuns.ReadLog(200, "joint_io");
  EXPECT_NE(log.find("self-check passed"), std::string::npos) << log;
  EXPECT_GT(DriverCount(log, "frames"), 3000.0) << log;
  std::printf("driver: frames %g lost %g late %g malformed %g\n", DriverCount(log, "frames"),
              DriverCount(log, "lost"), DriverCount(log, "late"), DriverCount(log, "malformed"));
  EXPECT_EQ(DriverCount(log, "malformed"), 0.0);
  EXPECT_NE(kRuns.ReadLog(200, "udp_image_emulator").find("outputs="), std::string::npos);
}

// The box reports `fault` from 1.0 s on: joint_io holds the arm (τ = g(q) − D q̇) at the first
// frame that carries it, within a period or two of the box's time base (the plant's first
// sample) plus imp_run's 20 ms marker slack, judged by the plant's ground truth; the arm is
// still held at the end (no re-arm) and joint_io's log names what the box reported.
std::string ExpectJointIoHeld(const std::string& fault, int domain, const std::string& named) {
  const std::string j = FaultRun(fault, domain, 1.0);
  test::ExpectHeldByGroundTruth(j, "joint_io", "joint_io_reason", "device fault", 3);
  EXPECT_EQ(RunNumber(j, "joint_io_mode"), 3.0) << j;  // safe stop, and still so
  const std::string log = kRuns.ReadLog(domain, "joint_io");
  EXPECT_NE(log.find("reports: " + named), std::string::npos) << log;
  return j;
}

TEST(UdpImage, AnAmplifierFaultEndsInJointIosHold) {
  ExpectJointIoHeld("--amp-fault 1.0", 201, "amplifier fault");
}

TEST(UdpImage, AnOpenEstopChainEndsInJointIosHold) {
  ExpectJointIoHeld("--estop 1.0:50", 202, "e-stop");
}

// An encoder error (50 ms, latched by the box): its samples are never used (no JointState on
// them, counted as rejected), so the run goes on only after a re-arm, which resets the box's
// latch (the cause is gone) and re-arms at its first healthy frame.
TEST(UdpImage, AnEncoderErrorEndsInJointIosHoldUntilAReArmResetsIt) {
  const std::string j = FaultRun("--encoder-error 1.0:50", 80, 1.0, "--rearm 1.4", 2.5);
  test::ExpectHeldByGroundTruth(j, "joint_io", "joint_io_reason", "", 3);
  EXPECT_NE(kRuns.ReadLog(80, "joint_io").find("reports: encoder error"), std::string::npos);
  EXPECT_GE(RunNumber(j, "joint_io_samples_rejected"), 60.0) << j;  // 0.4 s = 160 frames
  // (joint_io's re-arm time is on its own count of JointStates, which the refused frames do not
  // advance: not comparable with imp_run's.)
  EXPECT_EQ(RunNumber(j, "joint_io_mode_before_rearm"), 3.0) << j;
  EXPECT_NE(test::JsonText(j, "joint_io_reason").find("re-armed at t="), std::string::npos) << j;
  EXPECT_EQ(RunNumber(j, "joint_io_mode"), 2.0) << j;
}

// 5 % of the input frames lost: each is a period on the last encoder reading (no new torque
// for it), never eight in a row (device_lost_periods): the task goes on, and the losses are
// counted in joint_io's Diagnostics (deadline_missed: the driver's transport misses).
TEST(UdpImage, DroppedFramesAreCountedAndTheTaskGoesOn) {
  const std::string j = FaultRun("--drop 5 --seed 3", 81);
  const std::string log = kRuns.ReadLog(81, "joint_io"),
                    box = kRuns.ReadLog(81, "udp_image_emulator");
  const double lost = DriverCount(log, "lost"), dropped = BoxCount(box, "dropped");
  std::printf(
      "driver: frames %g lost %g; box: sent %g dropped %g; Diagnostics: deadline_missed %g\n",
      DriverCount(log, "frames"), lost, BoxCount(box, "sent"), dropped,
      RunNumber(j, "joint_io_deadline_missed"));
  EXPECT_GT(lost, 10.0);  // 2 s at 5 %: ~40
  EXPECT_LE(lost, dropped);
  // Diagnostics freeze at the end of the task, a little before the last frames.
  EXPECT_GE(RunNumber(j, "joint_io_deadline_missed"), 0.75 * lost) << j;
  const SystemConfig config = LoadSystemConfig(IMP_DEFAULT_CONFIG);
  if (test::HoldExplainedByAMachinePause(j, test::HoldAfter_s(config))) return;
  EXPECT_EQ(RunNumber(j, "joint_io_mode"), 2.0) << j;  // never held
  EXPECT_EQ(RunNumber(j, "controller_mode"), 2.0) << j;
}

// A box that sends nothing for 200 ms (frozen, or its cable pulled): after device_lost_periods
// (8) cycles on the same sample joint_io holds the arm on the last state it had, plus one period
// for the fault's instant, one for the box's time base and two of wall-clock slack; its hold
// torques still reach the amplifiers (the ground truth), and it stays held when the frames
// come back.
TEST(UdpImage, AStalledBoxIsALostStreamAndJointIoHolds) {
  const std::string j = FaultRun("--stall 200@1.0", 82, 1.0);
  test::ExpectHeldByGroundTruth(j, "joint_io", "joint_io_reason", "encoder stream lost", 12);
  EXPECT_EQ(RunNumber(j, "joint_io_mode"), 3.0) << j;
  const std::string log = kRuns.ReadLog(82, "joint_io"),
                    box = kRuns.ReadLog(82, "udp_image_emulator");
  EXPECT_GE(DriverCount(log, "lost"), 60.0) << log;  // 200 ms = 80 frames
  EXPECT_GE(RunNumber(j, "joint_io_deadline_missed"), 60.0) << j;
  EXPECT_GE(BoxCount(box, "stalled"), 70.0) << box;  // the box did stall
}

// joint_io frozen for 80 ms in contact (6 s into the task, the arm stretched out against the
// wall): the box's 50 ms watchdog turns the amplifiers off, and with them off no setpoint
// reaches the arm: the drives' brakes hold it (the plant's command watchdog, 100 ms). Before,
// the box applied zero torque and the arm fell 0.61 m. Judged by the plant's ground truth.
TEST(UdpImage, AFrozenHostTripsTheBoxWatchdogAndTheBrakesHoldTheArm) {
  const std::string j = FaultRun("", 85, 6.0, "--pause joint_io@6.0:0.08", 7.5);
  ASSERT_FALSE(j.empty());
  const std::string box = kRuns.ReadLog(85, "udp_image_emulator");
  std::printf("box: watchdog trips %g, answers while off %g; drop %.2f mm; plant: %s\n",
              BoxCount(box, "watchdog_trips"), BoxCount(box, "disabled_outputs"),
              1e3 * RunNumber(j, "fault_drop_m"), test::JsonText(j, "plant_reason").c_str());
  EXPECT_GE(BoxCount(box, "watchdog_trips"), 1.0) << box;
  EXPECT_GE(BoxCount(box, "disabled_outputs"), 1.0) << box;  // joint_io's answers, not applied
  EXPECT_NE(test::JsonText(j, "plant_reason").find("amplifier command watchdog"), std::string::npos)
      << j;
  EXPECT_EQ(RunNumber(j, "joint_io_mode"), 3.0) << j;  // joint_io held too, once it ran again
  EXPECT_LT(RunNumber(j, "fault_drop_m"), 0.01) << j;
  EXPECT_LE(test::JsonNumber(j, "fault_tau_max_Nm", 0), 150.0) << j;
  EXPECT_LE(test::JsonNumber(j, "fault_tau_max_Nm", 1), 15.0) << j;
}

// A re-arm after an amplifier fault that is gone (100 ms, latched by the box): joint_io resets
// the box's faults and re-arms at the first frame without one; the task goes on.
TEST(UdpImage, AReArmAfterAGoneAmplifierFaultResetsTheBox) {
  const std::string j = FaultRun("--amp-fault 1.0:100", 83, 1.0, "--rearm 1.5", 2.5);
  const double rearm = RunNumber(j, "rearm_at_s"), rearmed = RunNumber(j, "joint_io_rearmed_at_s");
  std::printf("re-arm sent at %.3f s, joint_io re-armed at %.3f s\n", rearm, rearmed);
  EXPECT_EQ(RunNumber(j, "joint_io_mode_before_rearm"), 3.0) << j;
  EXPECT_GE(rearmed, rearm - 0.0025) << j;
  EXPECT_LE(rearmed, rearm + 0.5) << j;  // Diagnostics: joint_io polls commands at 10 Hz
  EXPECT_EQ(RunNumber(j, "joint_io_mode"), 2.0) << j;
  EXPECT_LT(RunNumber(j, "fault_drop_m"), 0.01) << j;  // until the re-arm
  const std::string log = kRuns.ReadLog(83, "joint_io");
  EXPECT_NE(log.find("resetting the faults of UDP process image"), std::string::npos) << log;
  EXPECT_NE(log.find("re-armed at t="), std::string::npos) << log;
}

// A re-arm while the e-stop chain is still open: the reset clears nothing, joint_io refuses the
// re-arm after device_lost_periods frames that still report it, and the arm stays held.
TEST(UdpImage, AReArmIsRefusedWhileTheEstopChainIsOpen) {
  const std::string j = FaultRun("--estop 1.0", 84, 1.0, "--rearm 1.5", 2.5);
  EXPECT_EQ(RunNumber(j, "joint_io_mode"), 3.0) << j;
  EXPECT_NE(test::JsonText(j, "joint_io_reason").find("re-arm refused"), std::string::npos) << j;
  EXPECT_NE(test::JsonText(j, "joint_io_reason").find("still reports: e-stop"), std::string::npos)
      << j;
  EXPECT_LT(RunNumber(j, "fault_drop_m"), 0.01) << j;
  EXPECT_LE(RunNumber(j, "fault_tau_max_Nm", 0), 150.0) << j;
  EXPECT_LE(RunNumber(j, "fault_tau_max_Nm", 1), 15.0) << j;
}

// joint_io alone, refused while loading its configuration: exit 2, the reason, and nothing of
// DDS (its QoS line, logged after the configuration and before the participant, never comes).
void ExpectRefused(const std::string& device, const std::string& reason) {
  const CommandResult r = Execute(std::string(IMP_BIN_DIR) + "/imp_joint_io --clock wall " +
                                  "--domain 203 --device " + device);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(reason), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("QoS "), std::string::npos) << r.out;
}

TEST(UdpImage, RefusedPluginsStopJointIoBeforeDds) {
  const std::string dir = IMP_TEST_PLUGIN_DIR;
  ExpectRefused(dir + "/libimp_joint_device_test_other_version.so", "ABI version 2");
  ExpectRefused(dir + "/libimp_joint_device_test_no_api_symbol.so",
                "no symbol 'imp_joint_device_api'");
  ExpectRefused(dir + "/libimp_joint_device_test_missing_function.so", "has no 'write_torque'");
  ExpectRefused(dir + "/libimp_joint_device_test_failing_check.so",
                "self-check failed: amplifier 2 does not answer");
  // The real driver with no box on its port: its self-check waits 1 s for a frame.
  ExpectRefused("udp_image", "no frame from the box in 1000 ms");
}

TEST(UdpImage, LockstepIsRefusedByImpRun) {
  const CommandResult r = Execute(std::string(IMP_RUN_EXE) + " --joint-device udp_image");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--clock wall"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace imp
