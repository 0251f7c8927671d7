// imp_run --study for real: a small Monte Carlo study (3 draws, PD and Tanh-D, 1 s of the
// trajectory) run across the five processes in lockstep is the in-process study of imp_design
// sweep run by run, and its paired statistics are the sweep's; in wall mode the runs track the
// in-process ones; bad input stops before anything starts. DDS domains 61, 62 and 63.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "design/study_output.h"
#include "support/command.h"
#include "support/study_file.h"

namespace imp::tools {
namespace {

using test::WriteStudy;

using test::CommandResult;
using test::Execute;

constexpr const char* kStudy =
    "profile: rig\nduration_s: 1.0\nlaws: [pd, tanhd]\n"
    "uncertain:\n"
    "  coulomb_scale: {normal: [1.2, 0.1]}\n"
    "  inertia_scale: {normal: [1.04, 0.02]}\n"
    "  wall_x_m: {uniform: [0.975, 0.985]}\n"
    "  sensor_seed: true\n";

CommandResult ImpRun(const std::string& logs, const std::string& args) {
  return Execute(std::string(IMP_RUN_EXE) + " --qos " + IMP_DEFAULT_QOS + " --logs " + logs + " " +
                 args);
}

void ExpectSame(const Json& a, const Json& b, const std::string& what) {
  const double x = a.get<double>(), y = b.get<double>();
  EXPECT_LE(std::abs(x - y), 1e-12 * std::max(std::abs(x), std::abs(y))) << what;
}

// Mean, std and CI of every figure of `a` equal those of `b`.
void ExpectSameSummaries(const Json& a, const Json& b, const std::string& what) {
  for (const auto& [metric, summary] : b.items()) {
    if (!summary.is_object()) continue;
    ExpectSame(a[metric]["mean"], summary["mean"], what + " " + metric + " mean");
    ExpectSame(a[metric]["std"], summary["std"], what + " " + metric + " std");
    ExpectSame(a[metric]["ci95"][0], summary["ci95"][0], what + " " + metric + " ci95");
    ExpectSame(a[metric]["ci95"][1], summary["ci95"][1], what + " " + metric + " ci95");
  }
}

TEST(StudyRunsSystem, ThreeDrawsAcrossProcessesAreTheInProcessStudy) {
  const std::string study_file = WriteStudy("across", kStudy);
  const std::string logs = ::testing::TempDir() + "/study_runs_logs";
  std::filesystem::remove_all(logs);
  std::filesystem::create_directories(logs);
  const CommandResult r =
      ImpRun(logs, "--study " + study_file + " --runs 3 --seed 5 --json --domain 61");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("confirmed: 3 of 3 runs identical to in-process"), std::string::npos)
      << r.out;
  const std::vector<std::string> lines = test::JsonLines(r.out);
  ASSERT_EQ(lines.size(), 1u) << r.out;
  const Json j = test::ParseJson(lines[0]);
  ASSERT_TRUE(j.is_object()) << lines[0];
  EXPECT_TRUE(j["in_process"]["confirmed"].get<bool>()) << lines[0];
  EXPECT_EQ(j["in_process"]["identical_runs"].get<int>(), 3);

  // The same draws, runs and statistics as imp_design sweep with the same seed, in-process.
  const Study study = LoadStudy(study_file);
  const StudyResult sweep = RunStudy(study, 3, 5, 2);
  const Json expected = StudyJson(sweep, 3, 5);
  ASSERT_EQ(j["per_run"].size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    const Json& run = j["per_run"][k];
    EXPECT_EQ(run["wall_x_m"].get<double>(), sweep.draws[k].wall_x_m);
    EXPECT_EQ(run["sensor_seed"].get<unsigned>(), sweep.draws[k].sensor_seed);
    EXPECT_EQ(run["coulomb_scale"][1].get<double>(), sweep.draws[k].coulomb_scale(1));
    for (size_t d = 0; d < 2; ++d) {
      EXPECT_LE(run["designs"][d]["difference"].get<double>(), 1e-12);
      ExpectSame(run["designs"][d]["distributed"]["xi_L2_m"], Json(sweep.runs[d][k].xi_L2_m),
                 "run " + std::to_string(k) + " xi_L2_m");
      ExpectSame(run["designs"][d]["distributed"]["f_max_N"], Json(sweep.runs[d][k].f_max_N),
                 "run " + std::to_string(k) + " f_max_N");
    }
  }
  ASSERT_EQ(j["designs"].size(), 2u);
  for (size_t d = 0; d < 2; ++d) {
    EXPECT_EQ(j["designs"][d]["law"], expected["designs"][d]["law"]);
    ExpectSameSummaries(j["designs"][d]["monte_carlo"], expected["designs"][d]["monte_carlo"],
                        "design " + std::to_string(d));
  }
  ASSERT_EQ(j["pairs"].size(), 1u);
  ExpectSameSummaries(j["pairs"][0]["difference"], expected["pairs"][0]["difference"],
                      "pd - tanhd");
  // The draws differ, so the spread is not zero: the test compares statistics, not constants.
  EXPECT_GT(j["designs"][0]["monte_carlo"]["xi_L2_m"]["std"].get<double>(), 0.0);
  // What the processes read is in each run's folder.
  EXPECT_TRUE(std::filesystem::is_regular_file(logs + "/run_002/1_tanhd/config.yaml"));
  EXPECT_TRUE(std::filesystem::is_regular_file(logs + "/run_002/1_tanhd/rig_run002.yaml"));
  EXPECT_NE(r.out.find("Paired differences"), std::string::npos) << r.out;
}

// In wall mode the distributed runs are real-time runs: not identical to in-process (and not
// claimed to be), but the same draws and, per run, ‖ξ‖L2 within 25 % of the in-process run's
// (the tolerance of every wall-mode tracking test). 2 draws x 2 laws of 1 s: about 15 s.
TEST(StudyRunsSystem, WallClockRunsTrackTheInProcessStudy) {
  const std::string study_file = WriteStudy("wall", kStudy);
  const std::string logs = ::testing::TempDir() + "/study_runs_wall";
  std::filesystem::remove_all(logs);
  std::filesystem::create_directories(logs);
  const CommandResult r =
      ImpRun(logs, "--study " + study_file + " --runs 2 --seed 7 --clock wall --json --domain 63");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("wall clock: "), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("confirmed: "), std::string::npos) << r.out;
  const std::vector<std::string> lines = test::JsonLines(r.out);
  ASSERT_EQ(lines.size(), 1u) << r.out;
  const Json j = test::ParseJson(lines[0]);
  ASSERT_TRUE(j.is_object()) << lines[0];
  EXPECT_EQ(j["clock"], "wall");
  EXPECT_FALSE(j["in_process"]["confirmed"].get<bool>());
  const StudyResult sweep = RunStudy(LoadStudy(study_file), 2, 7, 2);
  ASSERT_EQ(j["per_run"].size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const Json& run = j["per_run"][k];
    EXPECT_EQ(run["wall_x_m"].get<double>(), sweep.draws[k].wall_x_m);
    for (size_t d = 0; d < 2; ++d) {
      const double wall = run["designs"][d]["distributed"]["xi_L2_m"].get<double>();
      const double ideal = run["designs"][d]["in_process"]["xi_L2_m"].get<double>();
      EXPECT_NEAR(ideal, sweep.runs[d][k].xi_L2_m, 1e-12 * ideal);
      EXPECT_LE(std::abs(wall - ideal), 0.25 * ideal)
          << "run " << k << " design " << d << ": wall " << wall << " m, in-process " << ideal;
    }
  }
}

TEST(StudyRunsSystem, BadInputIsRefusedBeforeAnythingStarts) {
  const std::string logs = ::testing::TempDir() + "/study_runs_bad";
  std::filesystem::remove_all(logs);
  std::filesystem::create_directories(logs);
  const std::string good = WriteStudy("good", kStudy);
  const std::string certain = WriteStudy("certain", "laws: [pd, tanhd]\n");
  const std::pair<std::string, std::string> cases[] = {
      {"--study " + good + " --runs 0", "--runs"},
      {"--study " + good + " --runs -3", "--runs"},
      {"--study " + good, "--runs"},
      {"--runs 3", "--study"},
      {"--study " + logs + "/missing.yaml --runs 3", "missing.yaml"},
      {"--study " + certain + " --runs 3", "no uncertain: block"},
      {"--study " + good + " --runs 3 --law pd", "--law"},
      {"--study " + good + " --runs 3 --kill plant@1", "--kill"},
  };
  for (const auto& [args, named] : cases) {
    const CommandResult r = ImpRun(logs, args + " --domain 62");
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(named), std::string::npos) << args << "\n" << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(logs + "/run_000")) << "a run was started";
}

}  // namespace
}  // namespace imp::tools
