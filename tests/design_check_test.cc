// imp_design check over the whole system: the shipped configuration passes with every shipped
// potential, and the loop in contact is checked at the poses where the path is beyond the wall.

#include <gtest/gtest.h>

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
  const DesignCheckSetup s = SystemDesignSetup(c);
  EXPECT_EQ(s.loop.contact_stiffness_N_m, Mat2(Vec2(1e4, 0).asDiagonal()));
  EXPECT_TRUE(s.loop.velocity_differenced);  // the rig profile: joint_io differentiates
  ASSERT_GT(s.contact_poses.size(), 5u);     // the last part of the path is beyond the wall
  EXPECT_EQ(s.contact_poses.back().t_s, c.trajectory.end_time_s());
}

}  // namespace
}  // namespace imp::tools
