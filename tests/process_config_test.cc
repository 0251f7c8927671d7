// Each process loads only its own section(s) of the system file: the same values as the whole
// system's composition, a refusal of errors in what it loads (unknown keys included), and no
// refusal of errors in the sections of others.

#include "force_sensor/process_config.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "experiment/system_config.h"
#include "imp/error.h"
#include "imp/system_file.h"
#include "impedance_controller/process_config.h"
#include "joint_io/process_config.h"
#include "trajectory_generator/process_config.h"

namespace imp {
namespace {

std::string ShippedConfig() {
  std::ifstream in(IMP_DEFAULT_CONFIG);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The shipped configuration with `from` replaced by `to`, as a file of this test's own.
std::string WriteVariant(const std::string& from, const std::string& to) {
  const std::string path = ::testing::TempDir() + "/imp_process_config_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                           ".yaml";
  std::ofstream(path) << Replace(ShippedConfig(), from, to);
  return path;
}

// The error `load` gives for the file at `path` ("" if none).
template <typename Load>
std::string ErrorOf(const std::string& path, Load load) {
  try {
    load(SystemFile::Load(path));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const auto kForceSensor = [](const SystemFile& f) { LoadForceSensorConfig(f); };
const auto kJointIo = [](const SystemFile& f) { LoadJointIoProcessConfig(f, "."); };
const auto kTrajectory = [](const SystemFile& f) { LoadTrajectoryProcessConfig(f); };
const auto kController = [](const SystemFile& f) { LoadControllerProcessConfig(f, ""); };

TEST(ProcessConfig, EachProcessLoadsWhatTheCompositionLoads) {
  const SystemConfig all = LoadSystemConfig(IMP_DEFAULT_CONFIG);
  const SystemFile file = SystemFile::Load(IMP_DEFAULT_CONFIG);
  EXPECT_EQ(file.timing().h_s, all.h_s);
  EXPECT_EQ(file.timing().duration_s, all.duration_s);
  EXPECT_EQ(LoadForceSensorConfig(file).range, all.force_sensor.range);
  EXPECT_EQ(LoadForceSensorConfig(file).bias_samples, all.force_sensor.bias_samples);
  const JointIoProcessConfig joint_io = LoadJointIoProcessConfig(file, ".");
  EXPECT_EQ(joint_io.nominal.m1_kg, all.nominal.m1_kg);
  EXPECT_EQ(joint_io.joint_io.h_s, all.joint_io.h_s);
  EXPECT_EQ(joint_io.joint_io.tau_limit_Nm, all.joint_io.tau_limit_Nm);
  EXPECT_EQ(joint_io.joint_io.safety.missed_limit, all.joint_io.safety.missed_limit);
  const TrajectoryProcessConfig trajectory = LoadTrajectoryProcessConfig(file);
  EXPECT_EQ(trajectory.trajectory.Evaluate(3.0).q_rad, all.trajectory.Evaluate(3.0).q_rad);
  const ControllerProcessConfig controller = LoadControllerProcessConfig(file, "tanhd");
  EXPECT_EQ(controller.controller.law, ParseLaw("tanhd"));
  EXPECT_EQ(controller.controller.gains.Kp, all.controller.gains.Kp);
  EXPECT_EQ(controller.controller.h_s, all.controller.h_s);
  EXPECT_EQ(controller.hold.tau_limit_Nm, all.joint_io.tau_limit_Nm);
  EXPECT_EQ(controller.hold.damping_Nms_rad, all.joint_io.safety.damping_Nms_rad);
}

TEST(ProcessConfig, ABadGainStopsOnlyTheController) {
  const std::string path = WriteVariant("    Kv: [60, 60]", "    Kv: [1, 1]");
  EXPECT_NE(ErrorOf(path, kController).find("controller.gains.Kv"), std::string::npos);
  EXPECT_EQ(ErrorOf(path, kForceSensor), "");
  EXPECT_EQ(ErrorOf(path, kJointIo), "");
  EXPECT_EQ(ErrorOf(path, kTrajectory), "");
}

TEST(ProcessConfig, ABadPlantValueStopsNoComponent) {
  const std::string path = WriteVariant("  substeps: 20", "  substeps: 0");
  for (const auto& load :
       {+[](const SystemFile& f) { kForceSensor(f); }, +[](const SystemFile& f) { kJointIo(f); },
        +[](const SystemFile& f) { kTrajectory(f); },
        +[](const SystemFile& f) { kController(f); }}) {
    EXPECT_EQ(ErrorOf(path, load), "");
  }
  EXPECT_THROW(LoadSystemConfig(path), Error);  // the composition owns plant:
}

TEST(ProcessConfig, EachProcessRefusesAnUnknownKeyInItsOwnSection) {
  const std::string sensor = WriteVariant("  bias_samples: 200", "  bias_samplez: 200");
  const std::string error = ErrorOf(sensor, kForceSensor);
  EXPECT_NE(error.find(sensor + ":"), std::string::npos) << error;
  EXPECT_NE(error.find("force_sensor: unknown key 'bias_samplez'"), std::string::npos) << error;
  EXPECT_EQ(ErrorOf(sensor, kJointIo), "");
  EXPECT_EQ(ErrorOf(sensor, kController), "");

  const std::string joint_io = WriteVariant("  velocity_cutoff_hz: 0", "  velocity_cutof_hz: 0");
  EXPECT_NE(ErrorOf(joint_io, kJointIo).find("joint_io: unknown key 'velocity_cutof_hz'"),
            std::string::npos);
  EXPECT_EQ(ErrorOf(joint_io, kController), "");  // it reads two keys of joint_io: only

  const std::string trajectory = WriteVariant("  segments:", "  segmentz:");
  EXPECT_NE(ErrorOf(trajectory, kTrajectory).find("unknown key 'segmentz'"), std::string::npos);
  EXPECT_EQ(ErrorOf(trajectory, kForceSensor), "");
}

TEST(ProcessConfig, TheControllerChecksTheTwoJointIoKeysOfItsSafeHold) {
  const std::string limit =
      WriteVariant("  tau_limit_Nm: [150.0, 15.0]", "  tau_limit_Nm: [0, 15]");
  EXPECT_NE(ErrorOf(limit, kController).find("joint_io.tau_limit_Nm: limits must be positive"),
            std::string::npos);
  EXPECT_NE(ErrorOf(limit, kJointIo).find("joint_io.tau_limit_Nm"), std::string::npos);
  const std::string damping =
      WriteVariant("    damping_Nms_rad: [20.0, 2.0]", "    damping_Nms_rad: [-1.0, 2.0]");
  EXPECT_NE(ErrorOf(damping, kController).find("joint_io.safety.damping_Nms_rad: must be >= 0"),
            std::string::npos);
  const std::string missed = WriteVariant("    missed_limit: 4", "    missed_limit: 0");
  EXPECT_EQ(ErrorOf(missed, kController), "");
  EXPECT_NE(ErrorOf(missed, kJointIo).find("joint_io.safety.missed_limit"), std::string::npos);
}

TEST(ProcessConfig, EveryProcessChecksTheSharedParts) {
  // Section names and timing: every process, whatever it loads besides.
  const std::string section = WriteVariant("force_sensor:\n", "force_sensr:\n");
  EXPECT_NE(ErrorOf(section, kJointIo).find("unknown key 'force_sensr'"), std::string::npos);
  const std::string timing = WriteVariant("  h_s: 0.0025", "  h_s: 1.0");
  EXPECT_NE(ErrorOf(timing, kForceSensor).find("timing.h_s: must be in [1e-5, 0.1] s"),
            std::string::npos);
  // The nominal model: every process that uses it.
  const std::string robot = WriteVariant("  m1_kg: 23.902", "  m1_kg: -1");
  EXPECT_NE(ErrorOf(robot, kTrajectory).find("robot.m1_kg"), std::string::npos);
  EXPECT_EQ(ErrorOf(robot, kForceSensor), "");
}

}  // namespace
}  // namespace imp
