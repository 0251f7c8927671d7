// imp_rogue's JSON line (tools/rogue/rogue_report.h): every field under its documented key, and
// a joint_io reason with quotes, backslashes, a newline and UTF-8 read back unchanged.

#include "rogue/rogue_report.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace imp::rogue {
namespace {

TEST(RogueReport, EveryFieldUnderItsKeyInOrder) {
  RogueOutcome o;
  o.kind = "step";
  o.sent = 40;
  o.joint_io.samples_rejected = 3;
  o.joint_io.mode = msg::Mode::kRunning;
  o.joint_io.torque_rate_limited = 17;
  o.tau_max_Nm = {150.0, 15.0};
  o.tau_rate_max_Nm_s = {12000.5, 1200.25};
  const Json j = Json::parse(DumpJson(RogueReportJson(o)));
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  EXPECT_EQ(keys,
            (std::vector<std::string>{"kind", "sent", "joint_io_rejected", "joint_io_mode",
                                      "joint_io_reason", "tau_max_Nm", "joint_io_rate_limited",
                                      "tau_rate_max_Nm_s", "joint_io_conflicting",
                                      "joint_io_command_writers", "ee_drop_m", "ee_shift_m"}));
  EXPECT_EQ(j["kind"], "step");
  EXPECT_EQ(j["sent"], 40);
  EXPECT_EQ(j["joint_io_rejected"], 3);
  EXPECT_EQ(j["joint_io_mode"], 2);  // a number, not a character
  EXPECT_EQ(j["joint_io_rate_limited"], 17);
  EXPECT_EQ(j["tau_max_Nm"][0].get<double>(), 150.0);
  EXPECT_EQ(j["tau_rate_max_Nm_s"][1].get<double>(), 1200.25);
}

TEST(RogueReport, AnyReasonSurvivesTheJsonLine) {
  RogueOutcome o;
  o.kind = "nan";
  o.joint_io.reason = "rejected \"NaN\" from C:\\rogue\nnext line \xcf\x84 = \xe2\x88\x9e";
  const std::string line = DumpJson(RogueReportJson(o));
  EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  EXPECT_EQ(Json::parse(line)["joint_io_reason"], o.joint_io.reason) << line;
}

}  // namespace
}  // namespace imp::rogue
