// Recordings put to use: the paper's experiment is recorded once (imp_run --record, lockstep,
// all three laws); its sensor and setpoint streams replayed into a fresh controller give back
// the recorded torques bit for bit, and imp_report renders every figure and the table from it.

#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "run/child_process.h"
#include "support/command.h"

namespace imp {
namespace {

using test::Execute;
using namespace std::chrono_literals;

constexpr int kRecordDomain = 226;
constexpr int kReplayDomain = 227;

class RecordingTest : public ::testing::Test {
 protected:
  // One recording of the three laws for every test of the suite (a lockstep run is exact).
  static void SetUpTestSuite() {
    dir_ = ::testing::TempDir() + "/replay_report";
    Execute("rm -rf '" + dir_ + "' && mkdir -p '" + dir_ + "/rec'");
    run_ = Execute(std::string(IMP_BIN_DIR) + "/imp_run --json --law all --logs " + dir_ +
                   " --domain " + std::to_string(kRecordDomain) + " --record " + dir_ +
                   "/rec/paper.mcap");
  }
  void SetUp() override { ASSERT_EQ(run_.status, 0) << run_.out; }

  static std::string Bin(const std::string& name) { return std::string(IMP_BIN_DIR) + "/" + name; }

  // Starts a fresh lockstep controller with `law` on the replay domain.
  static std::unique_ptr<tools::ChildProcess> Controller(const std::string& law) {
    return std::make_unique<tools::ChildProcess>(
        "controller",
        std::vector<std::string>{Bin("imp_impedance_controller"), "--clock", "lockstep", "--law",
                                 law, "--domain", std::to_string(kReplayDomain)},
        dir_ + "/controller_" + law + ".log");
  }

  static test::CommandResult ReplayPd() {
    return Execute(Bin("imp_replay") + " --input " + dir_ + "/rec/paper_pd.mcap --domain " +
                   std::to_string(kReplayDomain) +
                   " --allow imp/joint_state,imp/wrench,imp/cartesian_setpoint --lockstep --arm "
                   "--compare");
  }

  static inline std::string dir_;
  static inline test::CommandResult run_;
};

TEST_F(RecordingTest, ReplayIntoAFreshControllerReproducesTheRecordedTorques) {
  auto controller = Controller("pd");
  const test::CommandResult r = ReplayPd();
  EXPECT_EQ(r.status, 0) << r.out;
  // 10 s at 2.5 ms: every recorded JointCommand answered again, bit for bit.
  EXPECT_NE(r.out.find("4000 steps answered"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("compared 4000 JointCommands: 4000 identical, 0 never answered"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(controller->Stop(SIGINT, 30s), 0) << controller->LogTail(10);
}

TEST_F(RecordingTest, ReplayIntoADifferentControllerIsReportedAsADifference) {
  auto controller = Controller("hogan");  // another law: the comparison must notice
  const test::CommandResult r = ReplayPd();
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("compared 4000 JointCommands"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("4000 identical"), std::string::npos) << r.out;
  EXPECT_EQ(controller->Stop(SIGINT, 30s), 0) << controller->LogTail(10);
}

TEST_F(RecordingTest, ReportHasEveryFigureAndTheTableWithTheRunsFigures) {
  const std::string out = dir_ + "/report";
  const test::CommandResult r = Execute(Bin("imp_report") + " --out " + out + " " + dir_ + "/rec");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* fig : {"fig2_xy.png", "fig3_impedance_error.png", "fig4_forces.png",
                          "fig5_torques.png", "fig6_index.png", "fig2_contact_zoom.png",
                          "fig_per_law.png", "fig_lyapunov.png", "fig_joints.png"}) {
    std::ifstream png(out + "/" + fig, std::ios::binary);
    ASSERT_TRUE(png) << fig;
    std::string magic(8, '\0');
    png.read(magic.data(), 8);
    EXPECT_EQ(magic, "\x89PNG\r\n\x1a\n") << fig;
    png.seekg(0, std::ios::end);
    EXPECT_GT(png.tellg(), 10000) << fig << " looks empty";
  }
  std::ifstream md(out + "/report.md");
  const std::string table((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  std::ifstream js(out + "/summary.json");
  const Json summary = Json::parse(js);
  // The report scores each law as imp_run scored it live (same stream, same scoring).
  for (const std::string& line : test::JsonLines(run_.out)) {
    const std::string law = test::JsonText(line, "law");
    EXPECT_NE(table.find("| " + law + " | 1 |"), std::string::npos) << table;
    const auto of_law = std::find_if(summary.at("laws").begin(), summary.at("laws").end(),
                                     [&](const Json& l) { return l.at("law") == law; });
    ASSERT_NE(of_law, summary.at("laws").end()) << summary.dump(2);
    EXPECT_EQ(of_law->at("runs"), 1);
    const double live = test::JsonNumber(line, "xi_L2_m");
    EXPECT_NEAR(of_law->at("xi_L2_m").get<double>(), live, 1e-8 * live) << law;
  }
  EXPECT_NE(table.find("0.0054"), std::string::npos) << "paper's PD value missing: " << table;
  // A lockstep run has no latency or deadline-miss figure (tests/report_system_test.py: wall).
  EXPECT_EQ(table.find("fig_latency_cdf.png"), std::string::npos) << table;
  EXPECT_NE(table.find("| paper_pd.mcap | pd |"), std::string::npos) << table;
  EXPECT_NE(table.find("| lockstep |"), std::string::npos) << table;
}

TEST_F(RecordingTest, ReportRefusesWhatIsNotARecording) {
  const std::string bogus = dir_ + "/not_a_recording.mcap";
  std::ofstream(bogus) << "hello";
  const test::CommandResult bad = Execute(Bin("imp_report") + " --no-figures " + bogus);
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find(bogus), std::string::npos) << bad.out;
  const test::CommandResult missing = Execute(Bin("imp_report") + " " + dir_ + "/nothing_here");
  EXPECT_EQ(missing.status, 2) << missing.out;
  EXPECT_NE(missing.out.find("no such recording"), std::string::npos) << missing.out;
}

}  // namespace
}  // namespace imp
