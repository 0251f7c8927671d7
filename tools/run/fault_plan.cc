#include "run/fault_plan.h"

#include <algorithm>

#include "imp/error.h"
#include "runtime/cli.h"

namespace imp::tools {
namespace {

using Kind = FaultAction::Kind;

std::string Component(const std::string& option, const std::string& name) {
  const auto& all = SystemComponents();
  if (std::find(all.begin(), all.end(), name) == all.end())
    throw Error(option + ": unknown process '" + name + "'");
  return name;
}

double Seconds(const std::string& option, const std::string& text) {
  return runtime::ParseDoubleOption(option, text, 0.0, 1e6);
}

/// NAME@T of --kill and --restart: the process and T.
std::pair<std::string, double> NameAt(const std::string& option, const std::string& v) {
  const size_t at = v.find('@');
  if (at == std::string::npos) throw Error(option + ": expected NAME@T, got '" + v + "'");
  return {Component(option, v.substr(0, at)), Seconds(option, v.substr(at + 1))};
}

}  // namespace

FaultPlan ParseFaultPlan(const FaultOptions& o) {
  FaultPlan plan;
  auto& actions = plan.actions;
  const auto add = [&](Kind kind, double at_s, std::string process, std::string command,
                       int after) {
    actions.push_back({kind, at_s, std::move(process), std::move(command), after});
    return static_cast<int>(actions.size()) - 1;
  };
  if (!o.pause.empty()) {
    const size_t at = o.pause.find('@'), colon = o.pause.find(':');
    if (at == std::string::npos || colon == std::string::npos || colon < at)
      throw Error("--pause: expected NAME@T:D, got '" + o.pause + "'");
    const std::string name = Component("--pause", o.pause.substr(0, at));
    const double from = Seconds("--pause", o.pause.substr(at + 1, colon - at - 1));
    const double length = Seconds("--pause", o.pause.substr(colon + 1));
    const int stop = add(Kind::kPause, from, name, "", -1);
    add(Kind::kContinue, from + length, name, "", stop);
  }
  int previous_shell = -1;  // the --at commands run one after the other, in the given order
  for (const std::string& v : o.at) {
    const size_t colon = v.find(':');
    if (colon == std::string::npos || colon + 1 == v.size())
      throw Error("--at: expected T:COMMAND, got '" + v + "'");
    previous_shell = add(Kind::kShell, Seconds("--at", v.substr(0, colon)), "", v.substr(colon + 1),
                         previous_shell);
  }
  double kill_at_s = 0;
  if (!o.kill.empty()) std::tie(plan.killed, kill_at_s) = NameAt("--kill", o.kill);
  int restart = -1;
  if (!o.restart.empty()) {
    const auto [name, at_s] = NameAt("--restart", o.restart);
    if (name != plan.killed)
      throw Error("--restart " + name + ": only the process of --kill can be restarted");
    if (at_s <= kill_at_s) throw Error("--restart: must come after the --kill time");
    plan.restarted = name;
    // After the kill, which is tried later in the same poll: index known once it is added.
    restart = add(Kind::kRestart, at_s, name, "", -1);
  }
  if (o.rearm_at_s >= 0) add(Kind::kRearm, o.rearm_at_s, "", "", restart);
  if (!plan.killed.empty()) {
    const int kill = add(Kind::kKill, kill_at_s, plan.killed, "", -1);
    if (restart >= 0) actions[restart].after = kill;
  }
  return plan;
}

}  // namespace imp::tools
