// imp_report's summary.json (tools/report/report_writer.h), which plot_report.py reads: the
// documented keys, a recording path with quotes, backslashes and a newline read back
// unchanged, and runs grouped per recording (--by-recording).

#include "report/report_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "imp/json/json.h"

namespace imp::tools {
namespace {

ReportRun ScoredRunOf(const std::string& law, const std::string& source, double xi_L2_m) {
  ReportRun r;
  r.source = source;
  r.law = law;
  r.scored.metrics.xi_L2_m = xi_L2_m;
  r.scored.metrics.xi_dot_L2_m_s = 2 * xi_L2_m;
  r.scored.metrics.f_max_N = 16.0;
  ScoredSample s;
  s.x_m = s.x_d_m = s.x_fe_m = s.xi_m = s.xi_dot_m_s = s.f_e_N = s.tau_Nm = Vec2::Zero();
  r.scored.series = {s};
  r.J_mean = 0.25;
  return r;
}

Json ReadJson(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  return Json::parse(in);
}

TEST(ReportWriter, SummaryJsonKeepsOddRecordingPathsAndItsKeys) {
  const std::string dir = ::testing::TempDir() + "/report_writer_test";
  std::filesystem::remove_all(dir);
  const SystemConfig config = LoadSystemConfig(IMP_DEFAULT_CONFIG, "ideal");
  const std::string odd = "/data/run \"3\"\\take\n2/\xce\xbe.mcap";
  WriteReport(dir, config,
              {ScoredRunOf("pd", odd, 0.005), ScoredRunOf("pd", "/data/b.mcap", 0.006),
               ScoredRunOf("hogan", "/data/c.mcap", 0.1)});
  const Json j = ReadJson(dir + "/summary.json");
  EXPECT_EQ(j["wall_x_m"].get<double>(), config.plant.wall.point_m(0));
  EXPECT_EQ(j["tau_limit_Nm"][1].get<double>(), config.joint_io.tau_limit_Nm(1));
  ASSERT_EQ(j["runs"].size(), 3u);
  EXPECT_EQ(j["runs"][0]["source"], odd);
  EXPECT_EQ(j["runs"][0]["law"], "pd");
  EXPECT_EQ(j["runs"][1]["csv"], "runs/pd_2.csv");
  EXPECT_EQ(j["runs"][2]["csv"], "runs/hogan_1.csv");
  EXPECT_EQ(j["runs"][0]["J_mean"].get<double>(), 0.25);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/runs/pd_2.csv"));
  ASSERT_EQ(j["laws"].size(), 2u);
  EXPECT_EQ(j["laws"][0]["law"], "pd");
  EXPECT_EQ(j["laws"][0]["runs"], 2);
  EXPECT_DOUBLE_EQ(j["laws"][0]["xi_L2_m"].get<double>(),
                   std::sqrt((0.005 * 0.005 + 0.006 * 0.006) / 2));
  for (const char* key : {"xi_dot_L2_m_s", "J_mean", "paper_xi_L2_m", "paper_xi_dot_L2_m_s"}) {
    EXPECT_TRUE(j["laws"][1].contains(key)) << key;
  }
}

// imp_report --by-recording: the runs of one law from two set-ups (the sim devices and the real
// driver path) are combined per group and listed side by side, each with the paper's values.
TEST(ReportWriter, GroupedRunsOfOneLawStandSideBySide) {
  const std::string dir = ::testing::TempDir() + "/report_writer_groups";
  std::filesystem::remove_all(dir);
  std::vector<ReportRun> runs = {ScoredRunOf("pd", "/r/sim.mcap", 0.005),
                                 ScoredRunOf("pd", "/r/drivers.mcap", 0.006),
                                 ScoredRunOf("pd", "/r/sim.mcap", 0.007)};
  runs[0].group = runs[2].group = "sim";
  runs[1].group = "drivers";
  const std::vector<LawSummary> laws = SummariseByLaw(runs);
  ASSERT_EQ(laws.size(), 2u);
  EXPECT_EQ(laws[0].key, "pd@sim");
  EXPECT_EQ(laws[0].runs, 2);
  EXPECT_DOUBLE_EQ(laws[0].xi_L2_m, std::sqrt((0.005 * 0.005 + 0.007 * 0.007) / 2));
  EXPECT_EQ(laws[1].key, "pd@drivers");
  EXPECT_EQ(laws[1].runs, 1);
  EXPECT_EQ(laws[1].xi_L2_m, 0.006);
  EXPECT_EQ(laws[1].label.rfind("drivers: ", 0), 0u) << laws[1].label;
  WriteReport(dir, LoadSystemConfig(IMP_DEFAULT_CONFIG, "ideal"), runs);
  const Json j = ReadJson(dir + "/summary.json");
  EXPECT_EQ(j["runs"][1]["law"], "pd@drivers");  // what plot_report.py matches laws by
  EXPECT_EQ(j["runs"][2]["csv"], "runs/pd@sim_2.csv");
  EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/runs/pd@drivers_1.csv"));
  EXPECT_EQ(j["laws"][1]["law"], "pd@drivers");
  EXPECT_EQ(j["laws"][1]["paper_xi_L2_m"], j["laws"][0]["paper_xi_L2_m"]);  // PD's, for both
}

}  // namespace
}  // namespace imp::tools
