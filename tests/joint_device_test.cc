// The joint device boundary (joint_device.h, device_plugin.h, process_config.h): the plug-ins
// of tests/joint_device_plugins loaded with dlopen, each way one is refused with the reason
// and the place in the system file, and the simulated plant's table checked like any other.

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>

#include "imp/error.h"
#include "joint_io/device_plugin.h"
#include "joint_io/plant_device.h"
#include "joint_io/process_config.h"

namespace imp {
namespace {

std::string Plugin(const std::string& variant) {
  return std::string(IMP_TEST_PLUGIN_DIR) + "/libimp_joint_device_test_" + variant + ".so";
}

// The shipped configuration with `device` (YAML lines, indented by 4) as joint_io.device,
// inserted right after `joint_io:` (line 47): `device:` is line 48 of the file.
SystemFile WithDevice(const std::string& device) {
  std::ifstream in(IMP_DEFAULT_CONFIG);
  std::string text(std::istreambuf_iterator<char>(in), {});
  text = std::regex_replace(text, std::regex("\njoint_io:\n"), "\njoint_io:\n  device:\n" + device);
  // One file per test: ctest runs this binary's tests in parallel processes.
  const std::string path = ::testing::TempDir() + "/joint_device_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                           ".yaml";
  std::ofstream(path) << text;
  return SystemFile::Load(path);
}

// What opening the configured device throws ("" if it opens).
std::string OpenError(const std::string& device) {
  try {
    const JointIoProcessConfig c =
        LoadJointIoProcessConfig(WithDevice(device), IMP_TEST_PLUGIN_DIR);
    const ImpJointDeviceHost host{nullptr, nullptr, nullptr};
    OpenPluginDevice(c.device, host);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(JointDevice, AGoodPluginOpensPassesItsSelfCheckAndDeliversSamples) {
  const DevicePlugin p = LoadDevicePlugin(Plugin("good"));
  ASSERT_NE(p.api, nullptr);
  EXPECT_STREQ(p.api->name, "test_device");
  const ImpJointDeviceHost host{nullptr, nullptr, nullptr};
  JointDevice device(*p.api, host, {{"gain", "2"}}, p.library);
  device.SelfCheck();
  EXPECT_TRUE(device.Ready());
  EXPECT_TRUE(device.Enable(true));
  const auto s = device.WaitNext(0, std::chrono::milliseconds(1));
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->seq, 1u);
  EXPECT_TRUE(s->valid);
  EXPECT_EQ(s->faults, 0u);
  EXPECT_FALSE(s->reading.qd_rad_s.has_value());  // no velocity flag: joint_io differentiates
  EXPECT_EQ(device.Describe(), "test device");
}

TEST(JointDevice, APluginOfAnotherAbiVersionIsRefused) {
  try {
    LoadDevicePlugin(Plugin("other_version"));
    FAIL() << "loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ABI version 2, this joint_io speaks version 1"),
              std::string::npos)
        << e.what();
  }
}

TEST(JointDevice, APluginWithoutItsTableSymbolIsRefused) {
  try {
    LoadDevicePlugin(Plugin("no_api_symbol"));
    FAIL() << "loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no symbol 'imp_joint_device_api'"), std::string::npos)
        << e.what();
  }
}

TEST(JointDevice, APluginWithAFunctionMissingFromItsTableIsRefused) {
  try {
    LoadDevicePlugin(Plugin("missing_function"));
    FAIL() << "loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no 'write_torque'"), std::string::npos) << e.what();
  }
}

TEST(JointDevice, AFileThatIsNoLibraryIsRefused) {
  try {
    LoadDevicePlugin(IMP_DEFAULT_CONFIG);
    FAIL() << "loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot load joint device plug-in"), std::string::npos)
        << e.what();
  }
}

TEST(JointDevice, ConfigurationErrorsNameTheirPlaceInTheSystemFile) {
  const std::string plugin = "    plugin: " + Plugin("good") + "\n";
  EXPECT_EQ(OpenError(plugin), "");
  EXPECT_EQ(OpenError(plugin + "    params: {gain: 3}\n"), "");
  // The device's own error about a param is reported at that param.
  const std::string bad_gain = OpenError(plugin + "    params:\n      gain: -1\n");
  EXPECT_NE(bad_gain.find(".yaml:51:13"), std::string::npos) << bad_gain;
  EXPECT_NE(bad_gain.find("must be positive"), std::string::npos) << bad_gain;
  // A key the plug-in does not declare.
  const std::string unknown = OpenError(plugin + "    params: {gian: 3}\n");
  EXPECT_NE(unknown.find(".yaml:50:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("it takes: gain"), std::string::npos) << unknown;
  // The refused plug-ins, at `plugin`.
  const std::string version = OpenError("    plugin: " + Plugin("other_version") + "\n");
  EXPECT_NE(version.find(".yaml:49:13"), std::string::npos) << version;
  const std::string check = OpenError("    plugin: " + Plugin("failing_check") + "\n");
  EXPECT_NE(check.find(".yaml:49:13"), std::string::npos) << check;
  EXPECT_NE(check.find("self-check failed: amplifier 2 does not answer"), std::string::npos)
      << check;
  const std::string missing = OpenError("    plugin: nonexistent\n");
  EXPECT_NE(missing.find("libimp_joint_device_nonexistent.so"), std::string::npos) << missing;
}

TEST(JointDevice, TheDeviceSectionIsCheckedInShape) {
  const auto load_error = [](const std::string& device) -> std::string {
    try {
      LoadJointIoProcessConfig(WithDevice(device), ".");
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(load_error("    kind: plant\n"), "");
  EXPECT_NE(load_error("    kind: ethercat\n").find(":49:11: joint_io.device.kind: expected plant"),
            std::string::npos)
      << load_error("    kind: ethercat\n");
  EXPECT_NE(load_error("    kind: plant\n    plugin: x\n").find("exactly one of"),
            std::string::npos);
  EXPECT_NE(load_error("    kind: plant\n    params: {a: 1}\n").find("takes no params"),
            std::string::npos);
  EXPECT_NE(load_error("    plugin: x\n    parms: {}\n").find("parms"), std::string::npos);
  EXPECT_NE(load_error("    plugin: x\n    params: [1, 2]\n").find("expected a mapping"),
            std::string::npos);
}

TEST(JointDevice, PluginNamesAndPaths) {
  EXPECT_EQ(PluginFile("udp_image", "/etc/imp", "/opt/imp/bin"),
            "/opt/imp/bin/libimp_joint_device_udp_image.so");
  EXPECT_EQ(PluginFile("drivers/libmine.so", "/etc/imp", "/opt/imp/bin"),
            "/etc/imp/drivers/libmine.so");
  EXPECT_EQ(PluginFile("/lib/libmine.so", "/etc/imp", "/opt/imp/bin"), "/lib/libmine.so");
}

TEST(JointDevice, ThePlantDeviceTableIsCheckedLikeAPlugins) {
  EXPECT_EQ(CheckDeviceApi(PlantDeviceApi(), "plant"), "");
  ImpJointDeviceApi wrong = PlantDeviceApi();
  wrong.abi_version = 7;
  EXPECT_NE(CheckDeviceApi(wrong, "plant").find("version 7"), std::string::npos);
  wrong = PlantDeviceApi();
  wrong.size = 8;
  EXPECT_NE(CheckDeviceApi(wrong, "plant").find("8 bytes"), std::string::npos);
  wrong = PlantDeviceApi();
  wrong.wait_next = nullptr;
  EXPECT_NE(CheckDeviceApi(wrong, "plant").find("'wait_next'"), std::string::npos);
}

TEST(JointDevice, FaultBitsHaveNames) {
  EXPECT_EQ(DeviceFaultNames(0), "none");
  EXPECT_EQ(DeviceFaultNames(IMP_JOINT_FAULT_ESTOP | IMP_JOINT_FAULT_AMPLIFIER),
            "e-stop, amplifier fault");
  EXPECT_EQ(DeviceFaultNames(IMP_JOINT_FAULT_ENCODER | 0x100u), "encoder error, unknown bits");
}

}  // namespace
}  // namespace imp
