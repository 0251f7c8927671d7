// imp_design sweep's study: results independent of the number of threads, Monte Carlo draws
// paired across designs, and a bad study file refused at its line.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "design/paired_stats.h"
#include "design/study_output.h"
#include "imp/error.h"
#include "support/study_file.h"

namespace imp::tools {
namespace {

using test::WriteStudy;

std::vector<double> Column(const StudyResult& r, size_t design) {
  std::vector<double> v;
  for (const RunFigures& f : r.runs[design]) v.push_back(f.xi_L2_m);
  return v;
}

TEST(Study, ResultsDoNotDependOnTheNumberOfThreads) {
  const Study study = LoadStudy(WriteStudy("threads",
                                           "profile: rig\nduration_s: 1.0\ncheck: false\n"
                                           "laws: [pd, tanhd]\ngains: {Kp: [300, 600]}\n"
                                           "uncertain:\n"
                                           "  coulomb_scale: {normal: [1.2, 0.1]}\n"
                                           "  inertia_scale: {uniform: [1.0, 1.08]}\n"
                                           "  wall_x_m: {normal: [0.98, 0.003]}\n"
                                           "  sensor_seed: true\n"));
  const StudyResult one = RunStudy(study, 2, 7, 1);
  const StudyResult two = RunStudy(study, 2, 7, 2);
  ASSERT_EQ(one.designs.size(), 4u);  // 2 laws x 2 Kp
  EXPECT_EQ(StudyCsv(one), StudyCsv(two));
  EXPECT_EQ(DumpJson(StudyJson(one, 2, 7)), DumpJson(StudyJson(two, 2, 7)));
  // The draws differ from run to run and the same seed gives the same draws.
  EXPECT_NE(one.draws[0].coulomb_scale, one.draws[1].coulomb_scale);
  EXPECT_NE(one.draws[0].sensor_seed, one.draws[1].sensor_seed);
  EXPECT_EQ(DrawRuns(study, 2, 7)[1].wall_x_m, one.draws[1].wall_x_m);
  EXPECT_NE(DrawRuns(study, 2, 8)[1].wall_x_m, one.draws[1].wall_x_m);
  for (const RunFigures& f : one.runs[0]) EXPECT_TRUE(f.ran && f.finite);
}

TEST(Study, ZeroVarianceGivesZeroSpreadAndIdenticalLawsZeroDifference) {
  const Study study = LoadStudy(WriteStudy("fixed",
                                           "profile: rig\nduration_s: 0.5\ncheck: false\n"
                                           "laws: [pd, pd]\n"
                                           "uncertain:\n"
                                           "  coulomb_scale: {normal: [1.1, 0]}\n"
                                           "  inertia_scale: 1.02\n"
                                           "  wall_x_m: {uniform: [0.98, 0.98]}\n"));
  const StudyResult r = RunStudy(study, 3, 1, 2);
  const SampleSummary s = Summarize(Column(r, 0));
  EXPECT_EQ(s.std, 0.0);
  EXPECT_EQ(s.ci_low, s.ci_high);
  EXPECT_EQ(r.draws[2].coulomb_scale, Vec2(1.1, 1.1));
  const SampleSummary d = SummarizePairedDifference(Column(r, 0), Column(r, 1));
  EXPECT_EQ(d.mean, 0.0);
  EXPECT_EQ(d.ci_low, 0.0);
  EXPECT_EQ(d.ci_high, 0.0);
}

TEST(Study, AChangedQuantityChangesTheRun) {
  const Study study = LoadStudy(WriteStudy("wall",
                                           "profile: ideal\nduration_s: 10.0\ncheck: false\n"
                                           "laws: [pd]\n"
                                           "uncertain: {wall_x_m: {uniform: [0.95, 0.99]}}\n"));
  const StudyResult r = RunStudy(study, 2, 3, 2);
  EXPECT_NE(r.runs[0][0].f_max_N, r.runs[0][1].f_max_N);
  EXPECT_NE(r.draws[0].wall_x_m, r.draws[1].wall_x_m);
}

// Each bad file names its line and column and the key.
TEST(Study, ABadStudyFileIsRefusedAtItsLine) {
  const auto error = [](const std::string& name, const std::string& body) -> std::string {
    try {
      LoadStudy(WriteStudy(name, body));
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  {
    const std::string e = error("typo", "laws: [pd]\ngain: {Kp: [1]}\n");
    EXPECT_NE(e.find("typo.yaml:3:"), std::string::npos) << e;
    EXPECT_NE(e.find("gain"), std::string::npos) << e;
  }
  const std::string law = error("law", "laws: [pd, pid]\n");
  EXPECT_NE(law.find("law.yaml:2:"), std::string::npos) << law;
  EXPECT_NE(law.find("pid"), std::string::npos) << law;
  const std::string grid =
      error("grid", "laws: [pd]\ngains:\n  Kv: {from: 10, to: 20, steps: 0}\n");
  EXPECT_NE(grid.find("grid.yaml:4:"), std::string::npos) << grid;
  const std::string dist =
      error("dist", "laws: [pd]\nuncertain:\n  wall_x_m: {uniform: [0.99, 0.97]}\n");
  EXPECT_NE(dist.find("dist.yaml:4:"), std::string::npos) << dist;
  EXPECT_NE(dist.find("low <= high"), std::string::npos) << dist;
  const std::string gain = error("gain", "laws: [pd]\ngains: {Kp: [600, -1]}\n");
  EXPECT_NE(gain.find("gain.yaml:3:"), std::string::npos) << gain;
}

}  // namespace
}  // namespace imp::tools
