// imp_run --study's parts without DDS (tools/run/study_runs.h): a run's ControllerStates, in any
// order, give the figures the in-process sweep gives; the comparison counts identical runs; the
// summary says whether the study is confirmed.

#include "run/study_runs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>

#include "experiment/experiment.h"

namespace imp::tools {
namespace {

std::array<double, 2> A(const Vec2& v) { return {v(0), v(1)}; }

TEST(StudyRuns, ControllerStatesInAnyOrderGiveTheSweepsFigures) {
  SystemConfig c = LoadSystemConfig(IMP_DEFAULT_CONFIG, "rig", "tanhd");
  c.duration_s = 1.5;  // into contact: f_e and the torque peak are not zero
  std::vector<msg::ControllerState> states;
  RunExperiment(c, c.controller.law, [&](const CycleRecord& r) {
    msg::ControllerState s{};
    s.answered_seq = states.size() + 1;
    s.t_s = r.t_s;
    s.xi_m = A(r.xi_m);
    s.xi_dot_m_s = A(r.xi_dot_m_s);
    s.x_m = A(r.x_m);
    s.x_d_m = A(r.x_d_m);
    s.x_fe_m = A(r.x_fe_m);
    s.f_e_N = A(r.f_e_N);
    s.tau_Nm = A(r.tau_cmd_Nm);
    states.push_back(s);
  });
  std::shuffle(states.begin(), states.end(), std::mt19937(3));  // as DDS may deliver them
  const RunFigures distributed = FiguresFromStates(c, states), in_process = MeasureRun(c);
  ASSERT_TRUE(in_process.ran && in_process.finite);
  EXPECT_GT(in_process.f_max_N, 0.0);
  EXPECT_LE(FiguresDifference(distributed, in_process), kIdenticalTolerance);
  EXPECT_EQ(distributed.J_mean, in_process.J_mean);
  EXPECT_EQ(distributed.tau_peak_ratio, in_process.tau_peak_ratio);
  EXPECT_EQ(distributed.saturation_s, in_process.saturation_s);
}

TEST(StudyRuns, DifferenceIsRelativeAndRanMustAgree) {
  RunFigures a;
  a.ran = true;
  a.xi_L2_m = 0.02, a.xi_dot_L2_m_s = 0.1, a.f_max_N = 30, a.tau_peak_ratio = 0.5;
  a.J_mean = 0.3, a.saturation_s = 0;
  RunFigures b = a;
  EXPECT_EQ(FiguresDifference(a, b), 0.0);
  b.f_max_N = 30 * (1 + 1e-9);
  EXPECT_NEAR(FiguresDifference(a, b), 1e-9, 1e-12);
  RunFigures not_ran;
  EXPECT_TRUE(std::isinf(FiguresDifference(a, not_ran)));
  EXPECT_EQ(FiguresDifference(not_ran, not_ran), 0.0);  // both NaN: the same refusal
}

TEST(StudyRuns, ConfirmedOnlyWhenEveryRunOfEveryDesignIsIdentical) {
  const Study study = [] {
    const std::string path = ::testing::TempDir() + "/confirm.yaml";
    std::ofstream(path) << "config: " << IMP_DEFAULT_CONFIG
                        << "\nlaws: [pd, tanhd]\nuncertain: {sensor_seed: true}\n";
    return LoadStudy(path);
  }();
  StudyRuns s = MakeStudyRuns(ExpandDesigns(study), DrawRuns(study, 3, 1), "lockstep");
  for (size_t d = 0; d < 2; ++d) {
    for (size_t r = 0; r < 3; ++r) {
      RunFigures f;
      f.ran = f.finite = true;
      f.xi_L2_m = 0.01 * (1 + d + r), f.xi_dot_L2_m_s = 0.1, f.f_max_N = 20 + r;
      f.tau_peak_ratio = 0.4, f.J_mean = 0.2 + 0.01 * d, f.saturation_s = 0;
      s.distributed.runs[d][r] = s.in_process[d][r] = f;
    }
  }
  EXPECT_EQ(IdenticalRuns(s), 3);
  EXPECT_EQ(ConfirmationLine(s).rfind("confirmed: 3 of 3 runs identical to in-process", 0), 0u)
      << ConfirmationLine(s);
  Json j = StudyRunsJson(s, "confirm.yaml", 1);
  EXPECT_TRUE(j["in_process"]["confirmed"].get<bool>());
  EXPECT_NEAR(j["pairs"][0]["difference"]["xi_L2_m"]["mean"].get<double>(), -0.01, 1e-15);
  EXPECT_NEAR(j["pairs"][0]["difference"]["xi_L2_m"]["std"].get<double>(), 0.0, 1e-15);
  s.distributed.runs[1][2].J_mean *= 1 + 1e-6;  // one design of one run differs
  EXPECT_EQ(IdenticalRuns(s), 2);
  EXPECT_EQ(ConfirmationLine(s).rfind("NOT confirmed: 2 of 3", 0), 0u) << ConfirmationLine(s);
  EXPECT_FALSE(StudyRunsJson(s, "confirm.yaml", 1)["in_process"]["confirmed"].get<bool>());
  s.clock = "wall";
  EXPECT_EQ(ConfirmationLine(s).rfind("wall clock: 2 of 3", 0), 0u) << ConfirmationLine(s);
}

}  // namespace
}  // namespace imp::tools
