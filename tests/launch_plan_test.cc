// imp_run --launch FILE (tools/run/launch_plan.h): the holes `{}` and `{prefix=P}`, and the errors
// on a malformed plan, named by file and line.
#include "run/launch_plan.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace imp::tools {
namespace {

using Words = std::vector<std::string>;

const Words kOwn = {"/build/bin/imp_force_sensor", "--config", "/src/a.yaml", "--domain", "3"};

TEST(LaunchPlan, PlainHoleIsImpRunsOwnCommandLine) {
  EXPECT_EQ(ExpandLaunch({"/usr/bin/ssh", "imp@box", "{}", "--peer", "10.0.0.1"}, kOwn),
            (Words{"/usr/bin/ssh", "imp@box", "/build/bin/imp_force_sensor", "--config",
                   "/src/a.yaml", "--domain", "3", "--peer", "10.0.0.1"}));
}

TEST(LaunchPlan, PrefixHoleTakesTheBinaryFromThatHostsInstalledPrefix) {
  EXPECT_EQ(ExpandLaunch({"ssh", "{prefix=/opt/imp}", "--config", "/opt/imp/share/c.yaml"}, kOwn),
            (Words{"ssh", "/opt/imp/bin/imp_force_sensor", "--config", "/src/a.yaml", "--domain",
                   "3", "--config", "/opt/imp/share/c.yaml"}));
}

TEST(LaunchPlan, HolesAreRecognisedExactly) {
  EXPECT_EQ(LaunchHole("{}"), std::string());
  EXPECT_EQ(LaunchHole("{prefix=/usr}"), std::string("/usr"));
  EXPECT_FALSE(LaunchHole("{prefix=relative}"));  // a prefix is an absolute path
  EXPECT_FALSE(LaunchHole("{prefix=}"));
  EXPECT_FALSE(LaunchHole("{prefix=/usr"));
  EXPECT_FALSE(LaunchHole("prefix=/usr"));
}

std::string PlanFile(const std::string& text) {
  const std::string path = testing::TempDir() + "/launch_plan_test.tsv";
  std::ofstream(path) << text;
  return path;
}

TEST(LaunchPlan, ReadsOneLinePerProcessAndRefusesMalformedLines) {
  const LaunchPlan plan =
      LoadLaunchPlan(PlanFile("# comment\n\njoint_io\t{}\nforce_sensor\tssh\t{prefix=/usr}\n"));
  EXPECT_EQ(plan.at("joint_io"), (Words{"{}"}));
  EXPECT_EQ(plan.at("force_sensor"), (Words{"ssh", "{prefix=/usr}"}));

  for (const auto& [text, line] : std::vector<std::pair<std::string, int>>{
           {"joint_io\tssh\n", 1},                  // no hole
           {"joint_io\t{}\t{prefix=/usr}\n", 1},    // two holes
           {"# ok\njoint_io\t{prefix=opt}\n", 2},   // relative prefix: no hole
           {"joint_io\t{}\njoint_io\t{}\n", 2}}) {  // a process twice
    const std::string path = PlanFile(text);
    try {
      LoadLaunchPlan(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path + ":" + std::to_string(line) + ":"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace imp::tools
