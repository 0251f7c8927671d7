#pragma once
// imp_run's own DDS participant: it receives the ControllerState, Diagnostics and plant-truth
// streams of the running system into Observations, sends the ModeCommands (run, re-arm,
// stop) and reports its observers' failures in Diagnostics.
//
// Subscribes  imp/controller_state (ControllerState), imp/diagnostics (Diagnostics),
//             sim/plant_truth (PlantTruth).
// Publishes   imp/mode_command (ModeCommand kRun / kStop to "*"), imp/diagnostics (a failed
//             observer: component "recorder", "live" or "bridge", mode fault, source imp_run).

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "imp/contract/qos_profile.h"
#include "imp/transport/transport.h"
#include "run/observations.h"
#include "run/run_options.h"

namespace imp::tools {

class SystemMonitor {
 public:
  /// Joins the options' domain and network; keeps at most `steps` ControllerStates (and twice
  /// that of ground truth). Throws transport::TransportError.
  SystemMonitor(const RunOptions& o, const contract::QosProfile& qos, std::uint64_t steps);

  /// Every component in `names` has reported mode ready or later, and a ControllerState writer
  /// is matched.
  bool AllReady(const std::vector<std::string>& names) const;
  /// `name` has reported mode ready or later.
  bool Ready(const std::string& name) const;
  /// Why AllReady(names) is false, for the start-up timeout's message: each component not
  /// ready with its last mode and reason (or that none of its Diagnostics arrived), and how
  /// many Diagnostics and ControllerState writers this participant has matched.
  std::string WhyNotReady(const std::vector<std::string>& names) const;
  /// Every component in `names` has reported "task finished".
  bool AllFinished(const std::vector<std::string>& names) const;
  /// Latest Diagnostics mode of `name`; -1 if none was received.
  int Mode(const std::string& name) const;
  /// Forgets what `name` reported (a restarted process is ready only when it says so).
  void Forget(const std::string& name);
  std::size_t states_received() const;

  /// Plant time now [s]: in wall mode the newest ControllerState's t_s advanced by the
  /// CLOCK_MONOTONIC time since its stamp, so that this process's own delivery lag does not
  /// shift a fault's instant; in lockstep the newest t_s; 0 before any.
  double PlantNow() const;
  /// Plant time [s] as PlantNow reckons it, at the arrival of the newest PlantTruth (the last
  /// sample that came through a bridge before its end); -1 before any.
  double PlantAtLastTruth() const;

  void SendRun();    ///< ModeCommand run to "*" (seq 0)
  void SendRearm();  ///< the run command again with seq 2: an explicit re-arm
  void SendStop();   ///< ModeCommand stop to "*" (seq 1)
  /// Publishes one Diagnostics per failed observer (component: its name, mode fault, reason:
  /// "observer failed: …", source imp_run): at once for a new one, then all again every
  /// 0.5 s, as Diagnostics are best effort. Call at every poll.
  void ReportObservers(const std::vector<std::pair<std::string, std::string>>& failures);

  /// A copy of everything received so far.
  Observations Snapshot() const;
  std::map<std::string, msg::Diagnostics> Diagnostics() const;

 private:
  double PlantAtLocked(std::uint64_t monotonic_ns) const;
  bool ReadyLocked(const std::string& name) const;

  const bool wall_;
  const std::size_t steps_, truth_limit_;
  mutable std::mutex mutex_;
  Observations seen_;
  std::uint64_t last_truth_ns_ = 0;  ///< CLOCK_MONOTONIC arrival of the newest PlantTruth
  /// The writer each component's Diagnostics came from (to name the matched writers when a
  /// start-up times out).
  /// Diagnostics writer GUID -> the header.source of its first sample.
  std::map<std::array<std::uint8_t, 16>, std::string> diagnostics_writers_;
  msg::ModeCommand run_;
  // After the data they write to: readers stop delivering before it is destroyed.
  std::unique_ptr<transport::Participant> participant_;
  transport::Reader<msg::ControllerState> states_;
  transport::Reader<msg::Diagnostics> diagnostics_;
  transport::Reader<msg::PlantTruth> truth_;
  transport::Writer<msg::ModeCommand> commands_;
  transport::Writer<msg::Diagnostics> observer_reports_;
  std::size_t observers_reported_ = 0;
  std::uint64_t observer_report_seq_ = 0, next_observer_report_ns_ = 0;
};

}  // namespace imp::tools
