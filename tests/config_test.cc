// Bad configuration is refused with file, line, key and reason; the shipped one loads.

#include <gtest/gtest.h>

#include <algorithm>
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
  EXPECT_EQ(c.controller.law, Law::kPd);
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

}  // namespace
}  // namespace imp
