#include "run/run_json.h"

#include "imp/error.h"

namespace imp::tools {
namespace {

using Json = nlohmann::ordered_json;

void AddVerdict(Json& j, const FaultVerdict& v) {
  j["joint_io_mode"] = v.joint_io_mode;
  j["joint_io_reason"] = v.joint_io_reason;
  j["controller_mode"] = v.controller_mode;
  j["controller_reason"] = v.controller_reason;
  j["plant_mode"] = v.plant_mode;
  j["plant_reason"] = v.plant_reason;
  j["safe_by"] = v.safe_by;
  j["safe_drop_m"] = v.drop_m;
  j["truth_tau_max_Nm"] = v.tau_max_Nm;
  if (!v.fault) return;
  j["fault_at_s"] = v.fault_at_s;
  j["fault_window_s"] = v.fault_window_s;
  j["fault_drop_m"] = v.drop_m;
  j["fault_tau_max_Nm"] = v.tau_max_Nm;
  j["fault_safe_after_s"] = v.safe_after_s;
  j["rearm_at_s"] = v.rearm_at_s;
  j["joint_io_mode_before_rearm"] = v.joint_io_mode_before_rearm;
  j["controller_mode_before_rearm"] = v.controller_mode_before_rearm;
  j["joint_io_rearmed_at_s"] = v.joint_io_rearmed_at_s;
  j["xi_max_after_rearm_m"] = v.xi_max_after_rearm_m;
}

}  // namespace

Json RunJson(const RunRecord& r) {
  // The reproduction's own summary, so that both print the same scores under the same keys.
  Json j = imp::RunJson(r.summary);
  j["clock"] = r.clock;
  j["received"] = r.received;
  j["expected"] = r.expected;
  std::uint64_t misses = 0;
  for (const auto& [name, d] : r.diagnostics) misses += d.deadline_missed;
  j["deadline_missed"] = misses;
  const auto latency = [&](const char* name, double msg::Diagnostics::*field) {
    const auto d = r.diagnostics.find(name);
    return d == r.diagnostics.end() ? 0.0 : d->second.*field;
  };
  using D = msg::Diagnostics;
  j["latency_p50_us"] = latency("joint_io", &D::latency_p50_us);
  j["latency_p99_us"] = latency("joint_io", &D::latency_p99_us);
  j["latency_max_us"] = latency("joint_io", &D::latency_max_us);
  j["wrench_latency_p50_us"] = latency("impedance_controller", &D::latency_p50_us);
  j["wrench_latency_p99_us"] = latency("impedance_controller", &D::latency_p99_us);
  for (const auto& [name, d] : r.diagnostics) j[name + "_deadline_missed"] = d.deadline_missed;
  for (const auto& [name, d] : r.diagnostics) j[name + "_samples_rejected"] = d.samples_rejected;
  // Periods skipped by each clock-driven process (wall: the host or the process paused).
  for (const auto& [name, d] : r.diagnostics) j[name + "_overruns"] = d.overruns;
  // A second JointCommand writer, and JointStates it answered differently (neither used).
  const auto io = r.diagnostics.find("joint_io");
  j["conflicting_answers"] = io == r.diagnostics.end() ? 0 : io->second.conflicting_answers;
  j["command_writers"] = io == r.diagnostics.end() ? "" : io->second.command_writers;
  j["refused_participants"] = r.refused_participants;
  j["steps_per_s"] = r.steps_per_s;
  j["idle_poll_cpus"] = r.idle_poll_cpus;
  if (r.platform) {
    const runtime::StallSummary& p = *r.platform;
    j["host_late_over_1ms"] = p.late_over_1ms;
    j["host_late_over_5ms"] = p.late_over_5ms;
    j["host_late_max_us"] = p.late_max_us;
    j["host_probe_realtime"] = p.realtime_cpus == p.cpus && p.cpus > 0;
  }
  if (r.misses) {
    const MissReport& m = *r.misses;
    j["misses_timed"] = m.attribution.timed;
    j["misses_explained"] = m.attribution.explained;
    j["misses_explained_queued"] = m.attribution.explained_queued;
    j["misses_unexplained"] = m.attribution.unexplained();
    j["misses_untimed"] = m.untimed;
    Json first = Json::array();
    for (std::uint64_t t : m.attribution.unexplained_ns)
      first.push_back(1e-9 * static_cast<double>(static_cast<std::int64_t>(t - m.run_start_ns)));
    j["misses_unexplained_first_s"] = first;  // since the run command
    if (!m.missing.empty()) j["misses_timelines_missing"] = m.missing;
  }
  for (const auto& [name, u] : r.usage) {
    j[name + "_cpu_s"] = u.cpu_s;
    j[name + "_peak_rss_mib"] = u.peak_rss_mib;
  }
  AddVerdict(j, r.verdict);
  if (r.recorder_failure) j["recorder_failure"] = *r.recorder_failure;
  for (const auto& [name, what] : r.observer_failures) {
    if (name != "recorder") j[name + "_failure"] = what;
  }
  if (!r.stopped_early.empty()) j["stopped_early"] = r.stopped_early;
  if (!r.observer_reports.empty()) j["observers_in_diagnostics"] = r.observer_reports;
  if (r.recording) {
    j["recording_streams_before_fault"] = r.recording->streams;
    j["recording_states_before_fault"] = r.recording->states;
    j["recording_gaps_before_fault"] = r.recording->gaps;
  }
  return j;
}

}  // namespace imp::tools
