#include "run/fault_runner.h"

#include <signal.h>

#include <cstdio>
#include <cstdlib>

#include "imp/error.h"
#include "runtime/periodic_clock.h"

namespace imp::tools {

using Kind = FaultAction::Kind;

FaultRunner::FaultRunner(const FaultPlan& plan, Supervisor& children, SystemMonitor& monitor,
                         std::function<std::string(const std::string&)> restart_log)
    : plan_(plan),
      children_(children),
      monitor_(monitor),
      restart_log_(std::move(restart_log)),
      done_(plan.actions.size(), false) {}

void FaultRunner::Step(double t_s) {
  for (size_t i = 0; i < plan_.actions.size(); ++i) {
    const FaultAction& a = plan_.actions[i];
    if (done_[i] || t_s < a.at_s || (a.after >= 0 && !done_[a.after])) continue;
    if (a.kind == Kind::kRearm && !plan_.restarted.empty() && !monitor_.Ready(plan_.restarted))
      continue;  // "or as soon after as the restarted process is ready"
    Carry(a, t_s);
    done_[i] = true;
  }
}

bool FaultRunner::Done() const {
  for (bool d : done_) {
    if (!d) return false;
  }
  return true;
}

bool FaultRunner::Killed() const {
  for (size_t i = 0; i < plan_.actions.size(); ++i) {
    if (plan_.actions[i].kind == Kind::kKill && done_[i]) return true;
  }
  return false;
}

void FaultRunner::MarkFault(double plant_t_s, bool override_earlier) {
  if (record_.fault_t_s >= 0 && !override_earlier) return;
  record_.fault_t_s = plant_t_s;
  record_.fault_log_ns = runtime::RealtimeNs();
}

void FaultRunner::Carry(const FaultAction& a, double t_s) {
  switch (a.kind) {
    case Kind::kPause:
      children_.Signal(a.process, SIGSTOP);
      MarkFault(monitor_.PlantNow(), false);
      break;
    case Kind::kContinue:
      children_.Signal(a.process, SIGCONT);
      break;
    case Kind::kShell: {
      // The fault's instant: somewhere while the command runs (starting one takes tens of ms
      // on a loaded machine): fault_at_s is its start, fault_window_s its duration.
      const double before = monitor_.PlantNow();
      const std::uint64_t before_log_ns = runtime::RealtimeNs();
      const int rc = std::system(a.command.c_str());
      if (record_.fault_t_s < 0) {
        record_.fault_t_s = before;
        record_.fault_log_ns = before_log_ns;
        record_.fault_window_s = monitor_.PlantNow() - before;
      }
      std::fprintf(stderr, "imp_run: at %.2f s: '%s' (status %d)\n", t_s, a.command.c_str(), rc);
      if (rc != 0) throw Error("--at command failed: " + a.command);
      break;
    }
    case Kind::kRestart:
      monitor_.Forget(a.process);  // ready again only when it says so
      children_.Restart(a.process, restart_log_(a.process));
      std::fprintf(stderr, "imp_run: restarted %s at %.2f s\n", a.process.c_str(), t_s);
      break;
    case Kind::kRearm: {
      record_.joint_io_mode_before_rearm = monitor_.Mode("joint_io");
      record_.controller_mode_before_rearm = monitor_.Mode("impedance_controller");
      const double now = monitor_.PlantNow();
      monitor_.SendRearm();
      record_.rearm_t_s = now;
      std::fprintf(stderr, "imp_run: re-arm sent at %.2f s (t = %.4f s)\n", t_s, now);
      break;
    }
    case Kind::kKill: {
      const double now = monitor_.PlantNow();  // the last JointState answered before it
      children_.Kill(a.process);
      MarkFault(now, true);  // the kill's instant, whatever came before
      break;
    }
  }
}

}  // namespace imp::tools
