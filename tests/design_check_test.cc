// imp_design check over the whole system: the shipped configuration passes with every shipped
// potential, and the loop in contact is checked at the poses where the path is beyond the wall.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "design/system_design_check.h"
#include "imp/potential_registry.h"

namespace imp::tools {
namespace {

TEST(DesignCheck, TheShippedConfigurationPassesWithEveryShippedPotential) {
  for (const LawEntry& e : RegisteredLaws()) {
    if (e.make == nullptr) continue;  // Hogan (25): no potential; its torque reaches Table 1
    const SystemConfig c = LoadSystemConfig(IMP_DEFAULT_CONFIG, "", e.name);
    const std::vector<CheckRow> rows = CheckSystemDesign(c);
    EXPECT_EQ(FailedRows(rows), "") << e.name;
    EXPECT_EQ(rows.back().name, "peak_torque");
  }
}

TEST(DesignCheck, TheContactLoopIsChecked) {
  const SystemConfig c = LoadSystemConfig(IMP_DEFAULT_CONFIG);
  const DesignCheckSetup s = SystemDesignSetup(c, RunConfiguration(c));
  EXPECT_EQ(s.loop.contact_stiffness_N_m, Mat2(Vec2(1e4, 0).asDiagonal()));
  EXPECT_TRUE(s.loop.velocity_differenced);  // the rig profile: joint_io differentiates
  ASSERT_EQ(s.contact_poses.size(), 41u);    // operating points over the path
  EXPECT_FALSE(s.contact_poses.front().in_contact);
  EXPECT_TRUE(s.contact_poses.back().in_contact);  // the arm rests against the wall at t_f
  EXPECT_NEAR(s.contact_poses.back().t_s, c.trajectory.end_time_s(), c.h_s);
}

// The shipped configuration with timing.h_s = h and duration_s = 15 under the ideal profile.
SystemConfig WithPeriod(double h_s, const std::string& law) {
  std::ifstream in(IMP_DEFAULT_CONFIG);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
  };
  char h[64];
  std::snprintf(h, sizeof h, "h_s: %.9f", h_s);
  replace("h_s: 0.0025", h);
  replace("duration_s: 10.0", "duration_s: 15.0");
  const std::string path = ::testing::TempDir() + "/sampled_limit_" + law + ".yaml";
  std::ofstream(path) << yaml;
  return LoadSystemConfig(path, "ideal", law);
}

// Peak-to-peak of the wall-normal contact force over [t0, t0 + 1) s of a run [N].
double ForceSwing(const SystemConfig& c, double t0_s) {
  double lo = INFINITY, hi = -INFINITY;
  RunExperiment(c, c.controller.law, [&](const CycleRecord& r) {
    if (r.t_s < t0_s || r.t_s >= t0_s + 1.0) return;
    lo = std::min(lo, r.f_e_true_N(0));
    hi = std::max(hi, r.f_e_true_N(0));
  });
  return hi - lo;
}

// The check's largest stable period against the in-process run (sim/experiment, what
// imp_reproduce runs): 3 % below it the contact force's oscillation at rest against the wall
// (after t_f = 10 s) decays, 3 % above it grows.
TEST(DesignCheck, TheSampledLimitIsWhereTheSimulationTurnsUnstable) {
  for (const std::string law : {"pd", "tanhd"}) {
    const SystemConfig c = WithPeriod(0.0025, law);
    const std::vector<CheckRow> rows = CheckSystemDesign(c);
    const auto h_row = std::find_if(rows.begin(), rows.end(),
                                    [](const CheckRow& r) { return r.name == "sampled_h_max"; });
    ASSERT_NE(h_row, rows.end());
    const double h_max = h_row->value;
    EXPECT_NEAR(h_max, 5.0e-3, 0.3e-3) << law;  // the rest pose at the wall, friction f_c/ε
    for (const double factor : {0.97, 1.03}) {
      const SystemConfig run = WithPeriod(factor * h_max, law);
      const double growth = ForceSwing(run, 14.0) / ForceSwing(run, 11.0);
      if (factor < 1) {
        EXPECT_LT(growth, 1.0) << law << " at h = " << run.h_s;
      } else {
        EXPECT_GT(growth, 1.0) << law << " at h = " << run.h_s;
      }
    }
  }
}

}  // namespace
}  // namespace imp::tools
