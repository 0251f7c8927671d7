#pragma once
// Carries out a FaultPlan against the running system: signals and restarts through the
// Supervisor, re-arms and the plant time through the SystemMonitor, and notes in a FaultRecord
// what the fault judge needs (the fault's instant, the re-arm's).

#include <functional>
#include <string>
#include <vector>

#include "run/fault_plan.h"
#include "run/observations.h"
#include "run/supervisor.h"
#include "run/system_monitor.h"

namespace imp::tools {

class FaultRunner {
 public:
  /// `restart_log(name)`: the log file of a restarted process.
  FaultRunner(const FaultPlan& plan, Supervisor& children, SystemMonitor& monitor,
              std::function<std::string(const std::string&)> restart_log);

  /// Carries out every action due `t_s` seconds after the run command whose predecessor is done
  /// (a re-arm also waits for the restarted process to be ready). Throws imp::Error if an --at
  /// command fails.
  void Step(double t_s);
  /// Every action has been carried out.
  bool Done() const;
  /// The --kill has been carried out.
  bool Killed() const;
  const FaultRecord& record() const { return record_; }

 private:
  void Carry(const FaultAction& a, double t_s);
  void MarkFault(double plant_t_s, bool override_earlier);

  const FaultPlan& plan_;
  Supervisor& children_;
  SystemMonitor& monitor_;
  std::function<std::string(const std::string&)> restart_log_;
  std::vector<bool> done_;
  FaultRecord record_;
};

}  // namespace imp::tools
