// The JSON object of a run (sim/experiment/run_report.h): the keys imp_run, the tests and the
// deploy scripts read, numbers that read back bit for bit, and a profile name (a file path may
// be one) with quotes, backslashes and a newline that stays one valid line.

#include "experiment/run_report.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace imp {
namespace {

RunSummary Summary(const std::string& profile) {
  RunSummary r{ParseLaw("tanhd"), profile, {}};
  r.metrics.duration_s = 10.0;
  r.metrics.xi_L2_m = 0.1 + 0.2;  // 0.30000000000000004: the last bit must survive
  r.metrics.xi_dot_L2_m_s = 5.138123456789012e-3;
  r.metrics.f_max_N = 16.132;
  r.metrics.tau_peak_Nm = Vec2(124.873, 7.801);
  r.metrics.tau_rms_Nm = Vec2(1.0 / 3.0, 2.0 / 3.0);
  r.metrics.x_final_m = Vec2(0.9801, 0.1214);
  r.metrics.samples = 4000;
  return r;
}

TEST(RunReport, JsonHasEveryKeyInOrderAndExactNumbers) {
  const RunSummary r = Summary("rig");
  const std::string line = ToJson(r);
  ASSERT_EQ(line.back(), '}');  // imp_run appends its fields before the closing brace
  const Json j = Json::parse(line);
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"law", "profile", "xi_L2_m", "xi_dot_L2_m_s", "f_max_N",
                                            "tau_peak_Nm", "tau_rms_Nm", "x_final_m", "duration_s",
                                            "samples", "paper_xi_L2_m", "paper_xi_dot_L2_m_s"}));
  EXPECT_EQ(j["law"], "tanhd");
  EXPECT_EQ(j["profile"], "rig");
  EXPECT_EQ(j["xi_L2_m"].get<double>(), r.metrics.xi_L2_m);  // exactly, not nearly
  EXPECT_EQ(j["xi_dot_L2_m_s"].get<double>(), r.metrics.xi_dot_L2_m_s);
  EXPECT_EQ(j["tau_rms_Nm"][0].get<double>(), r.metrics.tau_rms_Nm(0));
  EXPECT_EQ(j["tau_rms_Nm"][1].get<double>(), r.metrics.tau_rms_Nm(1));
  EXPECT_EQ(j["x_final_m"][1].get<double>(), 0.1214);
  EXPECT_EQ(j["samples"], 4000);
  EXPECT_EQ(j["paper_xi_L2_m"].get<double>(), PaperResult("tanhd").xi_L2_m);
}

TEST(RunReport, ProfilePathWithQuotesBackslashesAndNewlineStaysOneValidLine) {
  const std::string profile = "/tmp/my \"odd\" dir\\sub\nline/prof\xc3\xa9.yaml";
  const std::string line = ToJson(Summary(profile));
  EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  EXPECT_EQ(Json::parse(line)["profile"], profile) << line;
}

}  // namespace
}  // namespace imp
