// Bad configuration is refused with file, line, key and reason; the shipped one loads.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "experiment/system_config.h"
#include "imp/error.h"

namespace imp {
namespace {

std::string ShippedConfig() {
  std::ifstream in(IMP_DEFAULT_CONFIG);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to a temporary file and returns the error LoadSystemConfig gives ("" if none).
std::string LoadError(const std::string& text, std::string* path_out = nullptr) {
  // One file per test: ctest runs these tests in parallel.
  const std::string path = ::testing::TempDir() + "/imp_config_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                           ".yaml";
  std::ofstream(path) << text;
  if (path_out) *path_out = path;
  try {
    LoadSystemConfig(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// 1-based line of the first occurrence of `needle` in `text`.
int LineOf(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(Config, ShippedConfigurationLoads) {
  const SystemConfig c = LoadSystemConfig(IMP_DEFAULT_CONFIG);
  EXPECT_DOUBLE_EQ(c.h_s, 0.0025);
  EXPECT_EQ(c.controller.law, ParseLaw("pd"));
  EXPECT_EQ(c.profile.name, "rig");
  EXPECT_DOUBLE_EQ(c.controller.gains.Kp(0, 0), 600);
  EXPECT_DOUBLE_EQ(c.plant.wall.point_m(0), 0.98);
  EXPECT_EQ(LoadSystemConfig(IMP_DEFAULT_CONFIG, "ideal").profile.name, "ideal");
}

TEST(Config, SyntaxErrorNamesFileAndLine) {
  const std::string text = Replace(ShippedConfig(), "    Kv: [60, 60]", "    Kv: [60, 60");
  std::string path;
  const std::string m = LoadError(text, &path);
  // yaml-cpp reports where it noticed the unclosed '[': the line of Kv or the next one.
  const int line = LineOf(text, "Kv: [60, 60");
  EXPECT_TRUE(m.find(path + ":" + std::to_string(line) + ":") != std::string::npos ||
              m.find(path + ":" + std::to_string(line + 1) + ":") != std::string::npos)
      << m;
  EXPECT_NE(m.find("YAML syntax error"), std::string::npos) << m;
}

TEST(Config, UnknownKeyNamesFileLineAndKey) {
  const std::string text = Replace(ShippedConfig(), "    Kv: [60, 60]", "    Kvv: [60, 60]");
  std::string path;
  const std::string m = LoadError(text, &path);
  EXPECT_NE(m.find(path + ":" + std::to_string(LineOf(text, "Kvv")) + ":"), std::string::npos) << m;
  EXPECT_NE(m.find("controller.gains"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key 'Kvv'"), std::string::npos) << m;
}

TEST(Config, WrongTypeNamesFileLineAndKey) {
  const std::string text = Replace(ShippedConfig(), "  h_s: 0.0025", "  h_s: fast");
  std::string path;
  const std::string m = LoadError(text, &path);
  EXPECT_NE(m.find(path + ":" + std::to_string(LineOf(text, "h_s: fast")) + ":"), std::string::npos)
      << m;
  EXPECT_NE(m.find("timing.h_s"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a number, got 'fast'"), std::string::npos) << m;
}

TEST(Config, MissingValueNamesFileLineAndKey) {
  const std::string text = Replace(ShippedConfig(), "  duration_s: 10.0", "  duration_s:");
  std::string path;
  const std::string m = LoadError(text, &path);
  EXPECT_NE(m.find(path + ":" + std::to_string(LineOf(text, "duration_s:")) + ":"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("timing.duration_s"), std::string::npos) << m;
  EXPECT_NE(m.find("missing value"), std::string::npos) << m;
}

TEST(Config, MissingSectionIsNamed) {
  const std::string text = Replace(ShippedConfig(), "timing:", "timings:");
  const std::string m = LoadError(text);
  EXPECT_NE(m.find("unknown key 'timings'"), std::string::npos) << m;
}

TEST(Config, GainsBreakingTheTheoremAreRefusedWithTheirLine) {
  const std::string text = Replace(ShippedConfig(), "    Kv: [60, 60]", "    Kv: [2, 60]");
  std::string path;
  const std::string m = LoadError(text, &path);
  EXPECT_NE(m.find(path + ":"), std::string::npos) << m;
  EXPECT_NE(m.find("Kv"), std::string::npos) << m;
  EXPECT_NE(m.find("eq. 33"), std::string::npos) << m;
}

TEST(Config, NonDiagonalGainIsRefused) {
  const std::string text =
      Replace(ShippedConfig(), "    Md: [2, 2]", "    Md: [[2, 0.1], [0.1, 2]]");
  const std::string m = LoadError(text);
  EXPECT_NE(m.find("Md"), std::string::npos) << m;
  EXPECT_NE(m.find("diagonal"), std::string::npos) << m;
}

TEST(Config, UnknownLawAndProfileAreNamed) {
  EXPECT_NE(LoadError(Replace(ShippedConfig(), "  law: pd", "  law: pid")).find("controller.law"),
            std::string::npos);
  const std::string m = LoadError(Replace(ShippedConfig(), "  profile: rig", "  profile: nosuch"));
  EXPECT_NE(m.find("nosuch.yaml: cannot open"), std::string::npos) << m;
}

TEST(Config, MissingFileIsNamed) {
  try {
    LoadSystemConfig("/nonexistent/system.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/system.yaml: cannot open"),
              std::string::npos);
  }
}

// Regressions found by tests/fuzz/fuzz_system_config (and its neighbours): each of these once
// escaped as another exception, lacked its line, or was accepted and failed after DDS start-up.

TEST(Config, EmptyDocumentIsRefusedAtItsFirstLine) {
  std::string path;
  const std::string m = LoadError("", &path);
  EXPECT_NE(m.find(path + ":1:1: the document must be a mapping"), std::string::npos) << m;
}

TEST(Config, NonScalarKeyIsAConfigurationError) {
  const std::string text = Replace(ShippedConfig(), "timing:", "? [timing, x]\n: 1\ntiming:");
  std::string path;
  const std::string m = LoadError(text, &path);  // was a YAML::TypedBadConversion escaping
  EXPECT_NE(m.find(path + ":" + std::to_string(LineOf(text, "? [timing")) + ":"), std::string::npos)
      << m;
  EXPECT_NE(m.find("keys must be plain names"), std::string::npos) << m;
}

TEST(Config, KeyGivenTwiceIsRefused) {
  const std::string text = Replace(ShippedConfig(), "  h_s: 0.0025", "  h_s: 0.0025\n  h_s: 0.01");
  std::string path;
  const std::string m = LoadError(text, &path);
  EXPECT_NE(m.find(path + ":" + std::to_string(LineOf(text, "h_s: 0.01")) + ":"), std::string::npos)
      << m;
  EXPECT_NE(m.find("timing: key 'h_s' given twice"), std::string::npos) << m;
}

TEST(Config, ProfileThatIsNoRegularFileIsRefusedWithoutReadingIt) {
  // /dev/zero would have been read for ever.
  const std::string m =
      LoadError(Replace(ShippedConfig(), "  profile: rig", "  profile: /dev/zero"));
  EXPECT_NE(m.find("/dev/zero: not a regular file"), std::string::npos) << m;
}

TEST(Config, LawOverrideIsCheckedAgainstTheGains) {
  // Hogan's law does not need eq. 33; the same gains under --law pd break it. Before, --law
  // replaced the law after the check and the controller failed only once DDS had started.
  std::string text = Replace(ShippedConfig(), "  law: pd", "  law: hogan");
  text = Replace(text, "    Kv: [60, 60]", "    Kv: [1, 1]");
  const std::string path = ::testing::TempDir() + "/imp_config_law_override.yaml";
  std::ofstream(path) << text;
  EXPECT_EQ(LoadSystemConfig(path).controller.law, ParseLaw("hogan"));
  try {
    LoadSystemConfig(path, "", "pd");
    FAIL() << "accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path + ":"), std::string::npos) << m;
    EXPECT_NE(m.find("controller.gains.Kv"), std::string::npos) << m;
    EXPECT_NE(m.find("eq. 33"), std::string::npos) << m;
    EXPECT_NE(m.find("with --law pd"), std::string::npos) << m;
  }
  EXPECT_EQ(LoadSystemConfig(path, "", "hogan").controller.law, ParseLaw("hogan"));
}

TEST(Config, OutOfRangeValuesNameTheirKey) {
  const struct {
    const char* from;
    const char* to;
    const char* key;
  } cases[] = {
      {"  m1_kg: 23.902", "  m1_kg: -1", "robot.m1_kg: link masses must be positive"},
      {"  duration_s: 10.0", "  duration_s: 1e300", "timing.duration_s: must be in (0, 3600]"},
      {"  h_s: 0.0025", "  h_s: 1e-300", "timing.h_s: must be in [1e-5, 0.1]"},
      {"    max_age_periods: 2.0", "    max_age_periods: 1e300",
       "joint_io.safety.max_age_periods: must be in (0, 1e6]"},
  };
  for (const auto& c : cases) {
    const std::string text = Replace(ShippedConfig(), c.from, c.to);
    std::string path;
    const std::string m = LoadError(text, &path);
    EXPECT_NE(m.find(path + ":" + std::to_string(LineOf(text, c.to + 2)) + ":"), std::string::npos)
        << m;
    EXPECT_NE(m.find(c.key), std::string::npos) << m;
  }
}

// Issue 18, row 8: every number has a physically meaningful range, refused outside it with
// file:line, the key and the allowed range (docs/configuration.md lists them).
TEST(Config, EveryNumberOutsideItsRangeIsRefusedWithTheRange) {
  const struct {
    const char* from;
    const char* to;
    const char* message;
  } cases[] = {
      {"    Kp: [600, 600]", "    Kp: [1e308, 600]",
       "controller.gains.Kp[0]: 1e+308 is outside the allowed range [0, 1e+06] N/m"},
      {"    Kd: [10, 10]", "    Kd: [10, 1e9]",
       "controller.gains.Kd[1]: 1e+09 is outside the allowed range [0, 1e+06] N/m"},
      {"    Bd: [25, 25]", "    Bd: [1e7, 25]",
       "controller.gains.Bd[0]: 1e+07 is outside the allowed range [0, 100000] N·s/m"},
      {"  m2_kg: 3.880", "  m2_kg: 5000",
       "robot.m2_kg: 5000 is outside the allowed range [0, 1000]"},
      {"  g_m_s2: 9.81", "  g_m_s2: 1e6", "robot.g_m_s2: 1e+06 is outside the allowed range"},
      {"  fc_Nm: [7.17, 1.734]", "  fc_Nm: [7.17, 1e9]", "robot.fc_Nm[1]: 1e+09 is outside"},
      {"q0_deg: [5.0, -5.0]", "q0_deg: [5.0, -5000.0]",
       "trajectory.segments[0].q0_deg[1]: -5000 is outside the allowed range [-360, 360] deg"},
      {"  singularity: {sigma_threshold_m: 0.01", "  singularity: {sigma_threshold_m: 5",
       "controller.singularity.sigma_threshold_m: 5 is outside the allowed range [0, 1] m"},
      {"    max_contact_force_N: 80.0", "    max_contact_force_N: 1e9",
       "controller.safety.max_contact_force_N: 1e+09 is outside"},
      {"  tau_limit_Nm: [150.0, 15.0]", "  tau_limit_Nm: [150.0, 1e9]",
       "joint_io.tau_limit_Nm[1]: 1e+09 is outside the allowed range [0, 10000] N·m"},
      {"  velocity_cutoff_hz: 0", "  velocity_cutoff_hz: 1000",
       "joint_io.velocity_cutoff_hz: 1000 is outside the allowed range [0, 200] Hz (Nyquist)"},
      {"    out_of_range_factor: 10.0", "    out_of_range_factor: 1e9",
       "joint_io.safety.out_of_range_factor: 1e+09 is outside"},
      {"    missed_limit: 4", "    missed_limit: 100000000",
       "joint_io.safety.missed_limit: 1e+08 is outside"},
      {"    damping_Nms_rad: [20.0, 2.0]", "    damping_Nms_rad: [1e9, 2.0]",
       "joint_io.safety.damping_Nms_rad[0]: 1e+09 is outside"},
      {"  bias_samples: 200", "  bias_samples: 100000000",
       "force_sensor.bias_samples: 1e+08 is outside"},
      {"  range: [130, 130, 400, 10, 10, 10]", "  range: [130, 130, 400, 10, 10, 1e9]",
       "force_sensor.range[5]: 1e+09 is outside"},
      {"    k_e_N_m: 10000.0", "    k_e_N_m: 1e12", "plant.wall.k_e_N_m: 1e+12 is outside"},
      {"    point_m: [0.98, 0.0]", "    point_m: [98, 0.0]",
       "plant.wall.point_m[0]: 98 is outside"},
  };
  for (const auto& c : cases) {
    const std::string text = Replace(ShippedConfig(), c.from, c.to);
    std::string path;
    const std::string m = LoadError(text, &path);
    const std::string to = std::string(c.to).substr(std::string(c.to).find_first_not_of(' '));
    EXPECT_NE(m.find(path + ":" + std::to_string(LineOf(text, to)) + ":"), std::string::npos) << m;
    EXPECT_NE(m.find(c.message), std::string::npos) << "expected '" << c.message << "', got " << m;
  }
}

TEST(Config, ProfileNumbersOutsideTheirRangeAreRefused) {
  const std::string profile = ::testing::TempDir() + "/imp_config_range_profile.yaml";
  std::ofstream(profile) << "payload_kg: 0.0\nwall: {mu: 0.3, damping_Ns_m: 1e9}\n";
  const std::string m =
      LoadError(Replace(ShippedConfig(), "  profile: rig", "  profile: " + profile));
  EXPECT_NE(m.find(profile + ":2:"), std::string::npos) << m;
  EXPECT_NE(m.find("wall.damping_Ns_m: 1e+09 is outside the allowed range [0, 1e+06] N·s/m"),
            std::string::npos)
      << m;
}

// Issue 18, row 9: a second YAML document was silently ignored (and with it `h_s: .nan`).
TEST(Config, SecondYamlDocumentIsRefusedAtItsLine) {
  const std::string text = ShippedConfig() + "---\ntiming:\n  h_s: .nan\n";
  std::string path;
  const std::string m = LoadError(text, &path);
  EXPECT_NE(m.find(path + ":" + std::to_string(LineOf(text, "---\ntiming")) + ":1: "),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("a second YAML document"), std::string::npos) << m;
  // An empty second document is a second document too, reported at its "---".
  const std::string empty_second = ShippedConfig() + "---\n";
  const std::string e = LoadError(empty_second, &path);
  EXPECT_NE(e.find(path + ":" + std::to_string(LineOf(empty_second, "\n---\n") + 1) +
                   ":1: a second YAML document"),
            std::string::npos)
      << e;
  // The end-of-document marker alone is not.
  EXPECT_EQ(LoadError(ShippedConfig() + "...\n"), "");
}

// Issue 18, rows 5 and 6, for configuration files: never read a directory, a device or a FIFO
// (which would block on open), nor more than 1 MiB.
TEST(Config, NonRegularAndHugeFilesAreRefusedWithoutReadingThem) {
  const std::string dir = ::testing::TempDir() + "/imp_config_hostile";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir + "/sub");
  const std::string fifo = dir + "/fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string huge = dir + "/huge.yaml";
  std::ofstream(huge).close();
  std::filesystem::resize_file(huge, (1 << 20) + 1);
  const struct {
    std::string path;
    const char* reason;
  } cases[] = {{dir + "/sub", "not a regular file (a directory)"},
               {"/dev/zero", "not a regular file (a device)"},
               {fifo, "not a regular file (a FIFO)"},
               {huge, "1048577 bytes, larger than the limit of 1 MiB"}};
  for (const auto& c : cases) {
    for (const bool as_profile : {false, true}) {
      std::string m;
      try {
        if (as_profile) {
          const std::string cfg = dir + "/with_profile.yaml";
          std::ofstream(cfg) << Replace(ShippedConfig(), "  profile: rig", "  profile: " + c.path);
          LoadSystemConfig(cfg);
        } else {
          LoadSystemConfig(c.path);
        }
      } catch (const Error& e) {
        m = e.what();
      }
      EXPECT_NE(m.find(c.path + ": " + c.reason), std::string::npos) << m;
    }
  }
}

TEST(Config, HugeWallNormalIsNormalisedNotOverflowed) {
  // norm() of (1e300, 0) overflows to inf: the wall was accepted, then refused by the plant.
  const std::string text =
      Replace(ShippedConfig(), "    normal: [1.0, 0.0]", "    normal: [1e300, 0]");
  const std::string path = ::testing::TempDir() + "/imp_config_huge_normal.yaml";
  std::ofstream(path) << text;
  const SystemConfig c = LoadSystemConfig(path);
  EXPECT_NEAR(c.plant.wall.normal(0), 1.0, 1e-15);
  EXPECT_EQ(c.plant.wall.normal(1), 0.0);
}

}  // namespace
}  // namespace imp
