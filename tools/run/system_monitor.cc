#include "run/system_monitor.h"

#include <algorithm>

#include "imp/contract/topics.h"
#include "runtime/periodic_clock.h"
#include "wire/convert.h"
#include "wire/inbound.h"

namespace imp::tools {
namespace {

namespace tp = transport;

std::unique_ptr<tp::Participant> Join(const RunOptions& o) {
  tp::ParticipantConfig pc;
  pc.vendor = tp::ParseVendor(o.default_vendor);
  pc.domain_id = o.domain;
  pc.name = "imp_run";
  if (!o.interface_address.empty()) {
    pc.loopback_only = false;
    pc.interface_address = o.interface_address;
    pc.allow_multicast = o.multicast;
  }
  pc.unicast_peers = o.peers;
  if (!pc.unicast_peers.empty()) pc.loopback_only = false;
  pc.discovery_servers = o.discovery_servers;
  pc.security_folder = SecurityFolder(o, "operator");
  return tp::CreateParticipant(pc);
}

}  // namespace

SystemMonitor::SystemMonitor(const RunOptions& o, const contract::QosProfile& qos,
                             std::uint64_t steps)
    : wall_(o.wall()),
      steps_(steps),
      truth_limit_(2 * steps),
      participant_(Join(o)),
      states_(participant_->CreateReader<msg::ControllerState>(
          contract::kControllerState, qos.state,
          [this](const msg::ControllerState& s) {
            std::lock_guard<std::mutex> lock(mutex_);
            if (seen_.states.size() < steps_) seen_.states.push_back(s);
          })),
      diagnostics_(participant_->CreateReaderWithOrigin<msg::Diagnostics>(
          contract::kDiagnostics, qos.diagnostics,
          [this](const msg::Diagnostics& d, const tp::SampleOrigin& origin) {
            if (!wire::ValidDiagnostics(d)) return;  // malformed (a rogue writer): never used
            std::lock_guard<std::mutex> lock(mutex_);
            diagnostics_writers_.try_emplace(origin.writer.bytes, d.header.source);  // once each
            if (d.header.source == "imp_run") {  // its own report of a failed observer
              seen_.observer_reports[d.component] = d.reason;
              return;
            }
            seen_.diagnostics[d.component] = d;
            if (d.reason.rfind("safe stop at t=", 0) == 0)
              seen_.first_safe_stop.emplace(d.component, d.reason);  // kept only the first time
          })),
      truth_(participant_->CreateReader<msg::PlantTruth>(contract::kPlantTruth, qos.state,
                                                         [this](const msg::PlantTruth& t) {
                                                           std::lock_guard<std::mutex> lock(mutex_);
                                                           last_truth_ns_ = runtime::MonotonicNs();
                                                           if (seen_.truth.size() < truth_limit_)
                                                             seen_.truth.push_back(t);
                                                         })),
      commands_(participant_->CreateWriter<msg::ModeCommand>(contract::kModeCommand, qos.command)),
      observer_reports_(
          participant_->CreateWriter<msg::Diagnostics>(contract::kDiagnostics, qos.diagnostics)) {
  std::lock_guard<std::mutex> lock(mutex_);
  seen_.states.reserve(steps_);
  seen_.truth.reserve(truth_limit_);
}

bool SystemMonitor::ReadyLocked(const std::string& name) const {
  const auto d = seen_.diagnostics.find(name);
  return d != seen_.diagnostics.end() && d->second.mode >= msg::Mode::kReady;
}

bool SystemMonitor::Ready(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return ReadyLocked(name);
}

bool SystemMonitor::AllReady(const std::vector<std::string>& names) const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const std::string& name : names) {
      if (!ReadyLocked(name)) return false;
    }
  }
  return states_.MatchedWriters() >= 1;
}

std::string SystemMonitor::WhyNotReady(const std::vector<std::string>& names) const {
  std::string out;
  const std::vector<std::string> stalled = participant_->Unauthenticated();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const std::string& name : names) {
      if (ReadyLocked(name)) continue;
      const auto d = seen_.diagnostics.find(name);
      out += "\n    " + name + ": ";
      if (d == seen_.diagnostics.end() &&
          std::find(stalled.begin(), stalled.end(), name) != stalled.end()) {
        out +=
            "discovered by imp_run but never authenticated (a DDS Security handshake that "
            "stalled; docs/deploy.md)";
      } else if (d == seen_.diagnostics.end()) {
        out += "no Diagnostics received (not discovered by imp_run, or not authenticated)";
      } else {
        out += std::string("mode ") + msg::EnumName(d->second.mode) + " (" + d->second.reason + ")";
      }
    }
  }
  // Which writers matched, by whose samples came from them: a component missing here was not
  // discovered (or not authenticated); one listed as silent matched but sent nothing.
  const tp::ReaderStatus s = diagnostics_.Status();
  std::string matched;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int i = 0; i < s.listed_writers; ++i) {
      const std::string guid = tp::ToString(s.writers[i].guid);
      const auto who = diagnostics_writers_.find(s.writers[i].guid.bytes);
      matched +=
          "\n      " + guid + " " +
          (who != diagnostics_writers_.end() ? who->second
                                             : "(nothing received: imp_run's own, or silent)");
    }
  }
  return out + "\n    imp_run matched " + std::to_string(s.matched_writers) +
         " Diagnostics writers and " + std::to_string(states_.MatchedWriters()) +
         " ControllerState writers; the Diagnostics writers:" + matched;
}

bool SystemMonitor::AllFinished(const std::vector<std::string>& names) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const std::string& name : names) {
    const auto d = seen_.diagnostics.find(name);
    if (d == seen_.diagnostics.end() || d->second.reason != "task finished") return false;
  }
  return true;
}

int SystemMonitor::Mode(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto d = seen_.diagnostics.find(name);
  return d == seen_.diagnostics.end() ? -1 : static_cast<int>(d->second.mode);
}

void SystemMonitor::Forget(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  seen_.diagnostics.erase(name);
}

std::size_t SystemMonitor::states_received() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return seen_.states.size();
}

double SystemMonitor::PlantAtLocked(std::uint64_t monotonic_ns) const {
  if (seen_.states.empty()) return 0.0;
  const msg::ControllerState& last = seen_.states.back();
  if (!wall_) return last.t_s;
  const auto since_ns = static_cast<std::int64_t>(monotonic_ns - last.header.stamp_ns);
  return last.t_s + 1e-9 * static_cast<double>(since_ns);
}

double SystemMonitor::PlantNow() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return PlantAtLocked(runtime::MonotonicNs());
}

double SystemMonitor::PlantAtLastTruth() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_truth_ns_ == 0 ? -1.0 : PlantAtLocked(last_truth_ns_);
}

void SystemMonitor::SendRun() {
  run_.header = wire::MakeHeader(0, 0, "imp_run");
  run_.target = "*";
  run_.command = msg::Command::kRun;
  commands_.Write(run_);
}

void SystemMonitor::SendRearm() {
  msg::ModeCommand rearm = run_;
  rearm.header.seq = 2;  // a new run command: re-arm
  commands_.Write(rearm);
}

void SystemMonitor::SendStop() {
  msg::ModeCommand finish = run_;
  finish.header.seq = 1;
  finish.command = msg::Command::kStop;
  commands_.Write(finish);
}

void SystemMonitor::ReportObservers(
    const std::vector<std::pair<std::string, std::string>>& failures) {
  const std::uint64_t now = runtime::MonotonicNs();
  if (failures.empty() ||
      (failures.size() == observers_reported_ && now < next_observer_report_ns_))
    return;
  observers_reported_ = failures.size();
  next_observer_report_ns_ = now + 500'000'000;
  for (const auto& [name, what] : failures) {
    msg::Diagnostics d;
    d.header = wire::MakeHeader(observer_report_seq_++, now, "imp_run");
    d.component = name.substr(0, msg::Diagnostics::kComponentMaxLength);
    d.mode = msg::Mode::kFault;
    d.reason = ("observer failed: " + what).substr(0, msg::Diagnostics::kReasonMaxLength);
    observer_reports_.Write(d);
  }
}

Observations SystemMonitor::Snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return seen_;
}

std::map<std::string, msg::Diagnostics> SystemMonitor::Diagnostics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return seen_.diagnostics;
}

}  // namespace imp::tools
