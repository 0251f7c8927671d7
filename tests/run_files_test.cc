// The draw -> configuration mapping of imp_run --study (design/run_files.h): the files written
// for one Monte Carlo run, loaded as the processes load them, are the configuration imp_design
// sweep runs in-process for that draw, and run the same experiment bit for bit.

#include "design/run_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "imp/error.h"
#include "support/study_file.h"

namespace imp::tools {
namespace {

using test::WriteStudy;

std::string Folder(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/" + name;
  std::filesystem::create_directories(dir);
  return dir;
}

// Every plant-side value a draw moves, and what the study sets, read back exactly.
void ExpectSameSystem(const SystemConfig& a, const SystemConfig& b) {
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.controller.law.name, b.controller.law.name);
  ASSERT_EQ(a.controller.law.potential != nullptr, b.controller.law.potential != nullptr);
  if (a.controller.law.potential) {
    EXPECT_EQ(a.controller.law.potential->Parameters(), b.controller.law.potential->Parameters());
  }
  EXPECT_EQ(a.controller.gains.Kp, b.controller.gains.Kp);
  EXPECT_EQ(a.controller.gains.Kv, b.controller.gains.Kv);
  EXPECT_EQ(a.controller.gains.Md, b.controller.gains.Md);
  EXPECT_EQ(a.plant.arm.I1_kgm2, b.plant.arm.I1_kgm2);
  EXPECT_EQ(a.plant.arm.I2_kgm2, b.plant.arm.I2_kgm2);
  EXPECT_EQ(a.plant.arm.fc_Nm, b.plant.arm.fc_Nm);
  EXPECT_EQ(a.plant.arm.fv_Nms_rad, b.plant.arm.fv_Nms_rad);
  EXPECT_EQ(a.plant.wall.point_m, b.plant.wall.point_m);
  EXPECT_EQ(a.plant.wall.normal, b.plant.wall.normal);
  EXPECT_EQ(a.plant.wall.mu, b.plant.wall.mu);
  EXPECT_EQ(a.plant.ft.seed, b.plant.ft.seed);
  EXPECT_EQ(a.plant.ft.noise_std, b.plant.ft.noise_std);
  EXPECT_EQ(a.plant.ft.offset, b.plant.ft.offset);
  EXPECT_EQ(a.plant.encoder.counts_per_rev, b.plant.encoder.counts_per_rev);
}

TEST(RunFiles, LoadBackAsTheSweepsConfigurationOfTheDraw) {
  const Study study = LoadStudy(WriteStudy("files",
                                           "profile: rig\nduration_s: 0.4\ncheck: false\n"
                                           "laws: [pd, {name: sat_pd, params: {delta_m: 0.02}}]\n"
                                           "gains: {Kp: [300, 700]}\n"
                                           "uncertain:\n"
                                           "  coulomb_scale: {normal: [1.2, 0.1]}\n"
                                           "  inertia_scale: {normal: [1.04, 0.02]}\n"
                                           "  wall_x_m: {uniform: [0.975, 0.985]}\n"
                                           "  sensor_seed: true\n"));
  ASSERT_TRUE(study.has_uncertainty);
  const std::vector<Design> designs = ExpandDesigns(study);
  ASSERT_EQ(designs.size(), 4u);
  std::vector<Draw> draws = DrawRuns(study, 2, 11);
  draws[1].sensor_seed = 4000000000u;  // beyond int: the profile keeps every 32-bit seed
  for (size_t r = 0; r < draws.size(); ++r) {
    for (size_t d = 0; d < designs.size(); ++d) {
      SCOPED_TRACE("run " + std::to_string(r) + " design " + std::to_string(d));
      const std::string dir = Folder("files_" + std::to_string(r) + "_" + std::to_string(d));
      const RunFiles files = WriteRunFiles(study, designs[d], draws[r], static_cast<int>(r), dir);
      const SystemConfig expected = ConfigFor(study, designs[d], &draws[r]);
      const SystemConfig loaded = LoadSystemConfig(files.config, "", designs[d].law.name);
      ExpectSameSystem(loaded, expected);
      EXPECT_NE(loaded.plant.wall.point_m, study.base.plant.wall.point_m);  // a draw moved it
      if (d == 0) {  // the experiment itself, bit for bit (both laws covered by run 0's designs)
        const RunFigures a = MeasureRun(expected), b = MeasureRun(loaded);
        ASSERT_TRUE(a.ran && a.finite);
        EXPECT_EQ(a.xi_L2_m, b.xi_L2_m);
        EXPECT_EQ(a.f_max_N, b.f_max_N);
        EXPECT_EQ(a.J_mean, b.J_mean);
        EXPECT_EQ(a.tau_peak_ratio, b.tau_peak_ratio);
      }
    }
  }
  EXPECT_EQ(LoadSystemConfig(Folder("files_1_0") + "/config.yaml").plant.ft.seed, 4000000000u);
}

TEST(RunFiles, ProfileRoundTripsEveryValue) {
  PlantProfile p = LoadSystemConfig(IMP_DEFAULT_CONFIG, "rig").profile;
  p.coulomb_scale = {0.1 + 0.2, 1.0 / 3.0};
  p.inertia_scale = {1.0 + 1e-15, 2.0 / 3.0};
  p.ft.seed = 4294967295u;
  const PlantProfile q =
      LoadPlantProfile(ConfigNode::LoadString(PlantProfileYaml(p), "profile"), "profile");
  EXPECT_EQ(q.coulomb_scale, p.coulomb_scale);
  EXPECT_EQ(q.inertia_scale, p.inertia_scale);
  EXPECT_EQ(q.viscous_scale, p.viscous_scale);
  EXPECT_EQ(q.payload_kg, p.payload_kg);
  EXPECT_EQ(q.ft.seed, p.ft.seed);
  EXPECT_EQ(q.ft.noise_std, p.ft.noise_std);
  EXPECT_EQ(q.ft.offset, p.ft.offset);
  EXPECT_EQ(q.encoder.counts_per_rev, p.encoder.counts_per_rev);
  EXPECT_EQ(q.encoder.reports_velocity, p.encoder.reports_velocity);
  EXPECT_EQ(q.wall_mu, p.wall_mu);
  EXPECT_EQ(q.wall_damping_Ns_m, p.wall_damping_Ns_m);
}

TEST(RunFiles, ASeedBeyond32BitsIsRefusedAtItsLine) {
  for (const char* seed : {"-1", "4294967296", "1.5"}) {
    try {
      LoadPlantProfile(ConfigNode::LoadString(std::string("ft: {seed: ") + seed + "}\n", "p.yaml"),
                       "p");
      ADD_FAILURE() << seed << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("p.yaml:1"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("[0, 4294967295]"), std::string::npos) << e.what();
    }
  }
}

TEST(RunFiles, AStudyWithoutUncertainDrawsNothing) {
  EXPECT_FALSE(LoadStudy(WriteStudy("certain", "laws: [pd]\n")).has_uncertainty);
  EXPECT_FALSE(LoadStudy(WriteStudy("empty", "laws: [pd]\nuncertain: {}\n")).has_uncertainty);
}

}  // namespace
}  // namespace imp::tools
