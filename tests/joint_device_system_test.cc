// joint_io through a joint device plug-in: the simulated rig over the UDP process image
// (imp_run --joint-device udp_image starts imp_udp_image_emulator, an I/O box on UDP port
// 34980 of loopback serving the plant's encoders and amplifiers, and joint_io loads
// libimp_joint_device_udp_image.so). The paper's experiment must track as through the plant
// device; a fault the box reports must end in joint_io's hold, judged by the plant's ground
// truth; a plug-in that is refused stops joint_io before it touches DDS (exit 2). Wall clock.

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

std::string Logs(int domain) {
  return ::testing::TempDir() + "/udp_image_" + std::to_string(domain);
}

CommandResult ImpRun(const std::string& args, int domain) {
  Execute("mkdir -p " + Logs(domain));
  return Execute(std::string(IMP_RUN_EXE) + " --json --clock wall --law pd --vendor fastdds " +
                 "--joint-device udp_image --logs " + Logs(domain) + " --domain " +
                 std::to_string(domain) + " " + args);
}

double Number(const std::string& json, const std::string& key, int index = -1) {
  const double v = index < 0 ? test::JsonNumber(json, key) : test::JsonNumber(json, key, index);
  if (std::isnan(v)) ADD_FAILURE() << "no " << key << " in " << json;
  return v;
}

std::string ReadLog(int domain, const std::string& name) {
  std::ifstream in(Logs(domain) + "/pd_" + name + ".log");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The count `key=N` in the driver's summary line of joint_io's log.
double DriverCount(const std::string& log, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(log, m, std::regex("UDP process image at [^\n]* " + key + "=([0-9]+)"))) {
    ADD_FAILURE() << "no " << key << " in the driver's summary of:\n" << log;
    return -1;
  }
  return std::stod(m[1]);
}

// The shipped configuration with a task of `duration_s`.
std::string ShortConfig(double duration_s) {
  std::ifstream in(IMP_DEFAULT_CONFIG);
  std::string text(std::istreambuf_iterator<char>(in), {});
  text = std::regex_replace(text, std::regex("duration_s: [0-9.]+"),
                            "duration_s: " + std::to_string(duration_s));
  const std::string path = ::testing::TempDir() + "/udp_image_short.yaml";
  std::ofstream(path) << text;
  return path + " --qos " + IMP_DEFAULT_QOS;
}

TEST(UdpImage, PaperExperimentInWallTimeTracksLikeThePlantDevice) {
  const CommandResult r = ImpRun("", 200);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto runs = test::JsonLines(r.out);
  ASSERT_EQ(runs.size(), 1u) << r.out;
  // The plant device in wall time tracks the lockstep reproduction within 25 % (system_test's
  // Wall tests); through the plug-in and the box it must too.
  const double lockstep =
      RunExperiment(LoadSystemConfig(IMP_DEFAULT_CONFIG), ParseLaw("pd")).xi_L2_m;
  const double udp = Number(runs[0], "xi_L2_m");
  std::printf("xi_L2: udp_image (wall) %.6f m, lockstep reproduction %.6f m (%+.1f %%)\n", udp,
              lockstep, 100 * (udp / lockstep - 1));
  EXPECT_NEAR(udp, lockstep, 0.25 * lockstep);
  EXPECT_EQ(Number(runs[0], "joint_io_mode"), 2.0) << runs[0];  // never held
  EXPECT_EQ(Number(runs[0], "controller_mode"), 2.0) << runs[0];
  const std::string log = ReadLog(200, "joint_io");
  EXPECT_NE(log.find("self-check passed"), std::string::npos) << log;
  EXPECT_GT(DriverCount(log, "frames"), 3000.0) << log;
  std::printf("driver: frames %g lost %g late %g malformed %g\n", DriverCount(log, "frames"),
              DriverCount(log, "lost"), DriverCount(log, "late"), DriverCount(log, "malformed"));
  EXPECT_EQ(DriverCount(log, "malformed"), 0.0);
  EXPECT_NE(ReadLog(200, "udp_image_emulator").find("outputs="), std::string::npos);
}

// The box reports `fault` from 1.0 s on (imp_run's judge marks the instant with a no-op --at):
// joint_io holds the arm (τ = g(q) − D q̇) at the first frame that carries it, within a period or
// two of the box's time base plus imp_run's 20 ms marker slack; the plant's ground truth: the
// tool drops < 1 cm, |τ| within Table 1.
void ExpectJointIoHeld(const std::string& fault, int domain, const std::string& named) {
  const CommandResult r = ImpRun(
      "--config " + ShortConfig(2.0) + " --joint-emulator \"" + fault + "\" --at 1.0:true", domain);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto runs = test::JsonLines(r.out);
  ASSERT_EQ(runs.size(), 1u) << r.out;
  const std::string& j = runs[0];
  std::printf("%s: held %.1f ms after the fault, drop %.2f mm, |tau| max %.1f / %.1f N·m\n",
              fault.c_str(), 1e3 * Number(j, "fault_safe_after_s"), 1e3 * Number(j, "fault_drop_m"),
              Number(j, "fault_tau_max_Nm", 0), Number(j, "fault_tau_max_Nm", 1));
  EXPECT_EQ(test::JsonText(j, "safe_by"), "joint_io") << j;
  EXPECT_EQ(Number(j, "joint_io_mode"), 3.0) << j;  // safe stop, and still so: no re-arm
  EXPECT_NE(test::JsonText(j, "joint_io_reason").find("device fault"), std::string::npos) << j;
  EXPECT_GE(Number(j, "fault_safe_after_s"), -0.020) << j;
  EXPECT_LE(Number(j, "fault_safe_after_s"), 3 * 0.0025) << j;
  EXPECT_LT(Number(j, "fault_drop_m"), 0.01) << j;
  EXPECT_LE(Number(j, "fault_tau_max_Nm", 0), 150.0);
  EXPECT_LE(Number(j, "fault_tau_max_Nm", 1), 15.0);
  const std::string log = ReadLog(domain, "joint_io");
  EXPECT_NE(log.find("reports: " + named), std::string::npos) << log;
}

TEST(UdpImage, AnAmplifierFaultEndsInJointIosHold) {
  ExpectJointIoHeld("--amp-fault 1.0", 201, "amplifier fault");
}

TEST(UdpImage, AnOpenEstopChainEndsInJointIosHold) {
  ExpectJointIoHeld("--estop 1.0:50", 202, "e-stop");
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
