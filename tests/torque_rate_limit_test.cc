// joint_io's torque-rate limit (|dτ/dt| per joint, `joint_io.safety.max_torque_rate_Nm_s`): a
// step is ramped, saturation comes first, the first command sets the base, bad configuration
// names file and key, and the default lies above what the paper's three laws need.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "experiment/experiment.h"
#include "imp/error.h"
#include "joint_io/joint_io.h"

namespace imp {
namespace {

constexpr double kH = 0.0025;

JointIoConfig Config(const Vec2& rate_Nm_s) {
  JointIoConfig c;
  c.h_s = kH;
  c.safety.max_torque_rate_Nm_s = rate_Nm_s;
  return c;
}

TEST(TorqueRateLimit, AStepIsRampedAtTheConfiguredRatePerJoint) {
  JointIo io(Config(Vec2(4000, 400)));  // 10 / 1 N·m per period
  EXPECT_EQ(io.Write(Vec2(0, 0)), Vec2(0, 0));
  EXPECT_FALSE(io.rate_limited());
  Vec2 tau = Vec2::Zero();
  int periods = 0;
  do {
    const Vec2 before = tau;
    tau = io.Write(Vec2(100, -10));
    EXPECT_LE(std::abs(tau(0) - before(0)), 10.0 + 1e-12);
    EXPECT_LE(std::abs(tau(1) - before(1)), 1.0 + 1e-12);
    ++periods;
  } while (tau != Vec2(100, -10) && periods < 100);
  EXPECT_EQ(periods, 10);                  // 100 N·m at 10 N·m per period, both joints together
  EXPECT_EQ(io.rate_limited_count(), 9u);  // the tenth step lands exactly, uncut
  // Down again: symmetric.
  EXPECT_EQ(io.Write(Vec2(-100, 10)), Vec2(90, -9));
  EXPECT_TRUE(io.rate_limited());
}

TEST(TorqueRateLimit, SaturationComesFirstAndNonFiniteKeepsTheLastTorque) {
  JointIo io(Config(Vec2(40000, 2000)));  // 100 / 5 N·m per period
  io.Write(Vec2(140, 14));
  // 1e6 is saturated to 150 first: the 10 N·m step is within the limit, not cut.
  EXPECT_EQ(io.Write(Vec2(1e6, 1e6)), Vec2(150, 15));
  EXPECT_FALSE(io.rate_limited());
  EXPECT_EQ(io.Write(Vec2(NAN, 0)), Vec2(150, 15));
  EXPECT_EQ(io.Write(Vec2(-1e6, -1e6)), Vec2(50, 10));
  EXPECT_TRUE(io.rate_limited());
}

TEST(TorqueRateLimit, TheFirstCommandSetsTheBase) {
  // Gravity compensation at start is a step from zero that no rate limit may delay.
  JointIo io(Config(Vec2(400, 40)));
  EXPECT_EQ(io.Write(Vec2(60, -3)), Vec2(60, -3));
  EXPECT_EQ(io.Write(Vec2(70, -3)), Vec2(61, -3));
}

std::string ShippedConfig() {
  std::ifstream in(IMP_DEFAULT_CONFIG);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Loads the shipped configuration with `line` in place of its joint_io.safety rate limit;
// returns the error.
std::string LoadWithSafetyLine(const std::string& line, std::string* path) {
  std::string text = ShippedConfig();
  const std::string shipped = "    max_torque_rate_Nm_s:";
  const std::size_t at = text.find(shipped);
  if (at != std::string::npos) text.erase(at, text.find('\n', at) + 1 - at);
  const std::string anchor = "    missed_limit:";
  text.insert(text.find(anchor), line + "\n");
  *path = ::testing::TempDir() + "/imp_rate_" +
          ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
  std::ofstream(*path) << text;
  try {
    const SystemConfig c = LoadSystemConfig(*path);
    EXPECT_EQ(c.joint_io.safety.max_torque_rate_Nm_s, Vec2(5000, 600));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(TorqueRateLimit, ConfigurationIsValidatedWithFileAndKey) {
  std::string path;
  EXPECT_EQ(LoadWithSafetyLine("    max_torque_rate_Nm_s: [5000, 600]", &path), "");
  for (const char* bad : {"    max_torque_rate_Nm_s: [0, 600]", "    max_torque_rate_Nm_s: [-1, 1]",
                          "    max_torque_rate_Nm_s: [.inf, 1]"}) {
    const std::string m = LoadWithSafetyLine(bad, &path);
    EXPECT_NE(m.find(path), std::string::npos) << bad << ": " << m;
    EXPECT_NE(m.find("joint_io.safety.max_torque_rate_Nm_s"), std::string::npos) << m;
    EXPECT_TRUE(m.find("positive") != std::string::npos || m.find("finite") != std::string::npos)
        << m;
  }
  const std::string wrong_type = LoadWithSafetyLine("    max_torque_rate_Nm_s: fast", &path);
  EXPECT_NE(wrong_type.find("joint_io.safety.max_torque_rate_Nm_s"), std::string::npos)
      << wrong_type;
  const std::string typo = LoadWithSafetyLine("    max_torque_rate: [5000, 600]", &path);
  EXPECT_NE(typo.find("max_torque_rate"), std::string::npos) << typo;
  EXPECT_NE(typo.find("unknown key"), std::string::npos) << typo;
}

// Peak |Δτ_applied| / h of the paper's experiment (after the first command), per joint.
Vec2 PeakRate(const SystemConfig& config, Law law) {
  Vec2 peak = Vec2::Zero(), last = Vec2::Zero();
  bool first = true;
  RunExperiment(config, law, [&](const CycleRecord& r) {
    if (!first) peak = peak.cwiseMax((r.tau_applied_Nm - last).cwiseAbs() / config.h_s);
    first = false;
    last = r.tau_applied_Nm;
  });
  return peak;
}

TEST(TorqueRateLimit, DefaultLeavesThePapersExperimentUnchanged) {
  for (const char* profile : {"ideal", "rig"}) {
    SystemConfig limited = LoadSystemConfig(IMP_DEFAULT_CONFIG, profile);
    SystemConfig unlimited = limited;
    unlimited.joint_io.safety.max_torque_rate_Nm_s = Vec2(1e12, 1e12);
    const Vec2 rate = limited.joint_io.safety.max_torque_rate_Nm_s;
    for (Law law : {ParseLaw("pd"), ParseLaw("tanhd"), ParseLaw("hogan")}) {
      const Vec2 peak = PeakRate(unlimited, law);
      std::printf("%s %s: peak |dtau/dt| %.0f / %.0f N·m/s, margin %.1fx / %.1fx\n", profile,
                  LawName(law), peak(0), peak(1), rate(0) / peak(0), rate(1) / peak(1));
      EXPECT_GE(rate(0), 2.0 * peak(0)) << profile << " " << LawName(law);
      EXPECT_GE(rate(1), 2.0 * peak(1)) << profile << " " << LawName(law);
      EXPECT_EQ(RunExperiment(limited, law).xi_L2_m, RunExperiment(unlimited, law).xi_L2_m);
    }
  }
}

}  // namespace
}  // namespace imp
