// The fault plan parsed from imp_run's options: the timed actions, their order and
// predecessors, and every malformed option refused with its name.

#include "run/fault_plan.h"

#include <gtest/gtest.h>

#include "imp/error.h"

namespace imp::tools {
namespace {

using Kind = FaultAction::Kind;

std::string ErrorOf(const FaultOptions& o) {
  try {
    ParseFaultPlan(o);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FaultPlan, NoOptionsNoActions) {
  const FaultPlan plan = ParseFaultPlan(FaultOptions{});
  EXPECT_TRUE(plan.actions.empty());
  EXPECT_EQ(plan.killed, "");
  EXPECT_EQ(plan.restarted, "");
}

TEST(FaultPlan, PauseIsAStopAndAContinueAfterIt) {
  FaultOptions o;
  o.pause = "impedance_controller@4:0.05";
  const FaultPlan plan = ParseFaultPlan(o);
  ASSERT_EQ(plan.actions.size(), 2u);
  EXPECT_EQ(plan.actions[0].kind, Kind::kPause);
  EXPECT_EQ(plan.actions[0].process, "impedance_controller");
  EXPECT_EQ(plan.actions[0].at_s, 4.0);
  EXPECT_EQ(plan.actions[1].kind, Kind::kContinue);
  EXPECT_DOUBLE_EQ(plan.actions[1].at_s, 4.05);
  EXPECT_EQ(plan.actions[1].after, 0);
  EXPECT_EQ(plan.killed, "");
}

TEST(FaultPlan, ShellCommandsRunInTheGivenOrder) {
  FaultOptions o;
  o.at = {"2.0:ip link set p-sensor up", "1.5:tc qdisc add dev x root netem delay 10ms"};
  const FaultPlan plan = ParseFaultPlan(o);
  ASSERT_EQ(plan.actions.size(), 2u);
  EXPECT_EQ(plan.actions[0].kind, Kind::kShell);
  EXPECT_EQ(plan.actions[0].command, "ip link set p-sensor up");
  EXPECT_EQ(plan.actions[0].after, -1);
  EXPECT_EQ(plan.actions[1].at_s, 1.5);
  EXPECT_EQ(plan.actions[1].command, "tc qdisc add dev x root netem delay 10ms");
  EXPECT_EQ(plan.actions[1].after, 0);  // not before the first, though due earlier
}

TEST(FaultPlan, KillRestartRearmChainAfterEachOther) {
  FaultOptions o;
  o.kill = "impedance_controller@1.5";
  o.restart = "impedance_controller@1.6";
  o.rearm_at_s = 2.5;
  const FaultPlan plan = ParseFaultPlan(o);
  EXPECT_EQ(plan.killed, "impedance_controller");
  EXPECT_EQ(plan.restarted, "impedance_controller");
  ASSERT_EQ(plan.actions.size(), 3u);
  const FaultAction& restart = plan.actions[0];
  const FaultAction& rearm = plan.actions[1];
  const FaultAction& kill = plan.actions[2];
  EXPECT_EQ(restart.kind, Kind::kRestart);
  EXPECT_EQ(rearm.kind, Kind::kRearm);
  EXPECT_EQ(kill.kind, Kind::kKill);
  EXPECT_EQ(kill.at_s, 1.5);
  EXPECT_EQ(restart.after, 2);
  EXPECT_EQ(rearm.after, 0);
  EXPECT_EQ(rearm.at_s, 2.5);
}

TEST(FaultPlan, ARearmAloneWaitsForNothing) {
  FaultOptions o;
  o.rearm_at_s = 3.0;
  const FaultPlan plan = ParseFaultPlan(o);
  ASSERT_EQ(plan.actions.size(), 1u);
  EXPECT_EQ(plan.actions[0].after, -1);
}

TEST(FaultPlan, MalformedOptionsAreRefusedWithTheirName) {
  const auto with = [](auto set) {
    FaultOptions o;
    set(o);
    return ErrorOf(o);
  };
  EXPECT_EQ(with([](FaultOptions& o) { o.kill = "impedance_controller"; }),
            "--kill: expected NAME@T, got 'impedance_controller'");
  EXPECT_EQ(with([](FaultOptions& o) { o.kill = "robot@3"; }), "--kill: unknown process 'robot'");
  EXPECT_NE(with([](FaultOptions& o) { o.kill = "plant@-1"; }).find("--kill: expected"),
            std::string::npos);
  EXPECT_EQ(with([](FaultOptions& o) { o.pause = "plant@3"; }),
            "--pause: expected NAME@T:D, got 'plant@3'");
  EXPECT_EQ(with([](FaultOptions& o) { o.pause = "arm@3:1"; }), "--pause: unknown process 'arm'");
  EXPECT_EQ(with([](FaultOptions& o) { o.at = {"3:"}; }), "--at: expected T:COMMAND, got '3:'");
  EXPECT_NE(with([](FaultOptions& o) { o.at = {"soon:true"}; }).find("--at: expected"),
            std::string::npos);
  EXPECT_EQ(with([](FaultOptions& o) { o.restart = "plant@3"; }),
            "--restart plant: only the process of --kill can be restarted");
  EXPECT_EQ(with([](FaultOptions& o) {
              o.kill = "plant@3";
              o.restart = "plant@2";
            }),
            "--restart: must come after the --kill time");
}

}  // namespace
}  // namespace imp::tools
