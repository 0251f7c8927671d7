// imp_run: the main job of the distributed system. Starts the five processes (plant,
// force_sensor, joint_io, trajectory_generator, impedance_controller) for the paper's
// experiment, waits until every one has matched its peers, sends the run command, carries out
// the fault plan, judges and scores the run, stops them, and prints the same table and JSON as
// imp_reproduce. Its parts: run_options (the command line), supervisor (the children),
// system_monitor (its DDS participant), fault_plan / fault_runner (the timed actions),
// fault_judge (the verdict), run_json (the report), study_runs (--study: a Monte Carlo study of
// imp_design sweep run across processes and compared with the in-process runs).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "design/run_files.h"
#include "design/study_output.h"
#include "experiment/run_report.h"
#include "experiment/system_config.h"
#include "imp/cli/app.h"
#include "imp/cli/data_dir.h"
#include "imp/contract/qos_profile.h"
#include "imp/design_check.h"
#include "imp/error.h"
#include "imp/transport/refusals.h"
#include "run/fault_judge.h"
#include "run/fault_plan.h"
#include "run/fault_runner.h"
#include "run/recording_check.h"
#include "run/run_json.h"
#include "run/run_options.h"
#include "run/status_file.h"
#include "run/study_runs.h"
#include "run/supervisor.h"
#include "run/system_launch.h"
#include "run/system_monitor.h"
#include "runtime/cpu_idle_poll.h"
#include "runtime/periodic_clock.h"
#include "runtime/stall_probe.h"
#include "runtime/stop_signal.h"
#include "score/state_score.h"

namespace {

using namespace imp;
using namespace imp::tools;

constexpr double kProbePeriod_s = 0.0005;  // the stall probe's period

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// What the platform and each process cost during the run, on stderr and into `r`.
void MeasureCosts(runtime::StallProbe* stall_probe, const Supervisor& children, RunRecord& r) {
  if (stall_probe) {
    const runtime::StallSummary p = stall_probe->Stop();
    r.platform = p;
    std::fprintf(stderr,
                 "imp_run: platform: %llu of %llu wake-ups of a SCHED_FIFO thread on %d CPUs "
                 "late by > 1 ms, the latest by %.2f ms%s\n",
                 static_cast<unsigned long long>(p.late_over_1ms),
                 static_cast<unsigned long long>(p.wakeups), p.cpus, p.late_max_us / 1e3,
                 p.realtime_cpus == p.cpus ? "" : " (probe not real-time: no permission)");
  }
  for (const auto& c : children.children()) {
    const ChildProcess::Usage u = c->ResourceUsage();
    r.usage.emplace_back(c->name(), u);
    std::fprintf(stderr, "imp_run: %-21s cpu %6.2f s, peak RSS %6.1f MiB\n", c->name().c_str(),
                 u.cpu_s, u.peak_rss_mib);
  }
}

/// The components a dead imp_bridge cuts off in lockstep, where the run cannot advance without
/// them (simulated time stands still): those of the other vendor behind the bridge once its end
/// is noted; none in wall mode (there the run goes on and the holds cover them) or while it runs.
std::vector<std::string> CutOffByBridge(const RunOptions& o, const Supervisor& children) {
  if (o.wall() || children.ObserverFailure("bridge").empty()) return {};
  return BridgedComponents(o);
}

/// One law from start to stop; throws imp::Error with the reason (and the failing process's
/// log) on failure. `states` (if given) receives the run's ControllerStates.
RunRecord RunLaw(const RunOptions& o, const SystemConfig& config, const FaultPlan& plan, Law law,
                 runtime::StopSignal& stop, std::vector<msg::ControllerState>* states = nullptr) {
  const contract::QosProfile qos =
      contract::LoadQosProfile(o.qos, contract::ParseClockMode(o.clock), config.h_s);
  const auto steps = static_cast<std::uint64_t>(std::llround(config.duration_s / config.h_s));
  SystemMonitor monitor(o, qos, steps);
  const std::string bin = cli::ProgramDirectory(), prefix = LogPrefix(o, law);
  Supervisor children(SystemProcesses(o, law, bin), StopOrder(), stop);
  StatusFile status(o.status_file);
  std::string phase = "starting";
  const auto report = [&](bool force) {
    status.Update(phase, LawName(law), children.children(), monitor.Diagnostics(), force);
  };
  children.OnPoll([&] {
    report(false);
    monitor.ReportObservers(children.observer_failures());
  });
  // In lockstep the processes behind imp_bridge take their steps only through it.
  for (const auto& [name, pid] : o.observed)
    children.WatchExternal(name, pid,
                           name == "bridge" && !BridgedComponents(o).empty() && !o.wall());

  // The recorder starts with the processes, which know of it (--observers 1): each writer is
  // ready once it has matched the system's readers and the recorder's too. A writer sends only
  // to the readers it has matched, and that the recorder's readers matched every writer says
  // nothing of the writers' side (with DDS Security that side once came 124 lockstep steps
  // later: never recorded). A count, so that the recorder's reader never stands in for a system
  // reader still being discovered (the plant's "F/T reader", seen over a lossy link).
  const std::string record_file = o.record.empty() ? "" : RecordingFile(o, law);
  if (!record_file.empty()) {
    std::vector<std::string> recorder_options = RecorderOptions(o, "recorder");
    recorder_options.insert(recorder_options.end(), {"--law", LawName(law)});  // its metadata
    std::string vendors;  // the provenance only imp_run knows (docs/recording.md)
    for (const std::string& name : SystemComponents()) {
      vendors += (vendors.empty() ? "" : ",") + name + "=" + o.VendorOf(name);
    }
    recorder_options.insert(
        recorder_options.end(),
        {"--info", "vendors=" + vendors, "--info", "profile=" + config.profile.name, "--info",
         "plant_substeps=" + std::to_string(config.plant.substeps)});
    children.StartRecorder(bin + "/imp_record", recorder_options, record_file, o.record_compression,
                           prefix + "recorder.log");
  }
  // Start-up: every process has matched its peers (Diagnostics mode >= ready).
  children.WaitUntil([&] { return monitor.AllReady(SystemComponents()); }, 60,
                     "waiting for every process to match its peers",
                     [&] { return monitor.WhyNotReady(SystemComponents()); });
  if (!record_file.empty()) {
    children.WaitUntil([&] { return children.RecorderReady(); }, 60,
                       "waiting for the recorder to match");
  }
  // The live view once the processes are ready: it only watches, and may miss the first samples.
  if (o.live) {
    children.StartLive(
        bin + "/imp_live", RecorderOptions(o, "live"),
        std::vector<std::string>{"--bind", o.live_bind, "--port", std::to_string(o.live_port)},
        prefix + "live.log");
  }
  // Covers the run from its command to its end: a deadline missed while the machine itself
  // paused shows here as a late wake-up of a real-time thread.
  std::unique_ptr<runtime::StallProbe> stall_probe;
  if (o.stall_probe && o.wall())
    stall_probe = std::make_unique<runtime::StallProbe>(
        std::chrono::nanoseconds(std::llround(kProbePeriod_s * 1e9)), 99);
  const std::uint64_t run_start_ns = runtime::MonotonicNs();
  monitor.SendRun();
  phase = "running";
  report(true);
  const auto started = std::chrono::steady_clock::now();
  FaultRunner faults(plan, children, monitor,
                     [&](const std::string& name) { return prefix + name + "_restarted.log"; });
  // After a kill the run lasts duration_s of wall time: judged by ground truth. In lockstep
  // also until the killed process can have been noticed: by its liveliness or its silence,
  // both bounded by the periodic stream's lease (+ 1 s for the checks' own polling).
  double killed_run_s = config.duration_s;
  for (const FaultAction& a : plan.actions) {
    if (a.kind == FaultAction::Kind::kKill && !o.wall()) {
      const double lease_s = std::chrono::duration<double>(
                                 qos.periodic.liveliness_lease.value_or(std::chrono::seconds(10)))
                                 .count();
      killed_run_s = std::max(killed_run_s, a.at_s + lease_s + 1.0);
    }
  }
  // A wall run normally ends when every step's ControllerState has arrived; states lost on the
  // way (a cut link) are made up by the cycles after the task. If they stop coming instead (a
  // controller that holds behind a dead bridge, one that skipped cycles), the run ends by its
  // clock: once kWallGrace_s after the task's duration no state arrived for kWallGrace_s.
  constexpr double kWallGrace_s = 1.0;
  // A lockstep state is never made up: once the plant has finished the task, the states that
  // have not come kLostGrace_s after the last one never will (this participant fell more than
  // the state stream's history behind), and waiting on would only wait for --timeout.
  constexpr double kLostGrace_s = 5.0;
  std::uint64_t states_seen = 0;
  double last_state_t = 0;
  children.WaitUntil(
      [&] {
        const double t = SecondsSince(started);
        faults.Step(t);
        if (monitor.states_received() != states_seen) {
          states_seen = monitor.states_received();
          last_state_t = t;
        }
        if (!CutOffByBridge(o, children).empty()) return true;  // it cannot advance: stop now
        if (!plan.killed.empty()) return faults.Killed() && t >= killed_run_s;
        if (o.wall() && t >= config.duration_s + kWallGrace_s && t - last_state_t >= kWallGrace_s)
          return faults.Done();
        if (!o.wall() && t - last_state_t >= kLostGrace_s && monitor.AllFinished({"plant"}))
          return faults.Done();
        return faults.Done() && monitor.states_received() >= steps;
      },
      o.timeout_s + config.duration_s, "waiting for the task to finish");
  const double run_s = SecondsSince(started);
  if (o.wall() && monitor.states_received() < steps) {
    std::fprintf(stderr,
                 "imp_run: the run's clock ended it with %llu of %llu ControllerStates received "
                 "(none for %.1f s: the controller stopped answering)\n",
                 static_cast<unsigned long long>(monitor.states_received()),
                 static_cast<unsigned long long>(steps), kWallGrace_s);
  }

  std::string lost;  // lockstep states that never came: the run cannot be scored
  if (!o.wall() && plan.killed.empty() && CutOffByBridge(o, children).empty() &&
      monitor.states_received() < steps) {
    lost = "lockstep: the plant finished its task, but only " +
           std::to_string(monitor.states_received()) + " of " + std::to_string(steps) +
           " ControllerStates came (none for " + std::to_string(static_cast<int>(kLostGrace_s)) +
           " s): the controller stopped publishing them, or imp_run's reader fell more than the "
           "state stream's history behind (was imp_run paused or starved?); the run cannot be "
           "scored";
    std::fprintf(stderr, "imp_run: %s\n", lost.c_str());
  }

  RunRecord r;
  std::uint64_t steps_run = steps;  // fewer if the run stopped early
  if (const std::vector<std::string> behind = CutOffByBridge(o, children); !behind.empty()) {
    steps_run = monitor.states_received();
    std::string names;
    for (const std::string& name : behind) names += (names.empty() ? "" : ", ") + name;
    r.stopped_early = "the lockstep run cannot advance without the bridge (" + names +
                      " behind it): stopped after " + std::to_string(steps_run) + " of " +
                      std::to_string(steps) + " steps";
    std::fprintf(stderr, "imp_run: %s; stopping the processes in stop order\n",
                 r.stopped_early.c_str());
    monitor.ReportObservers(children.observer_failures());  // at once, not at the next poll
  }
  MeasureCosts(stall_probe.get(), children, r);
  std::fprintf(stderr, "imp_run: %s %s: %llu steps in %.2f s (%.0f steps/s)\n", LawName(law),
               o.clock.c_str(), static_cast<unsigned long long>(steps_run), run_s,
               static_cast<double>(steps_run) / run_s);
  // Judged by ground truth before the stop command changes any mode. A wall run whose plant
  // is behind a dead imp_bridge has that end as its fault: its instant is the newest ground
  // truth that came through the bridge, and the holds (joint_io: encoder stream lost) are
  // judged from there.
  FaultRecord judged = faults.record();
  if (o.wall() && Bridged(o, "plant") && judged.fault_t_s < 0 &&
      !children.ObserverFailure("bridge").empty())
    judged.fault_t_s = monitor.PlantAtLastTruth();
  r.verdict = JudgeFault(monitor.Snapshot(), judged);

  // End of task: every process freezes its counters and reports them, then all are stopped;
  // every process must exit 0 on SIGTERM.
  phase = "stopping";
  report(true);
  monitor.SendStop();
  std::vector<std::string> reporting = children.Running();  // those publishing Diagnostics
  for (const std::string& box : {kNetFtEmulator, kUdpImageEmulator})
    reporting.erase(std::remove(reporting.begin(), reporting.end(), box), reporting.end());
  if (!children.ObserverFailure("bridge").empty()) {  // those behind it cannot be heard
    reporting.erase(std::remove_if(reporting.begin(), reporting.end(),
                                   [&](const std::string& name) { return Bridged(o, name); }),
                    reporting.end());
  }
  children.WaitUntil([&] { return monitor.AllFinished(reporting); }, 30,
                     "waiting for the final diagnostics");
  const std::string failures = children.Stop();
  const FaultRecord& fault = faults.record();
  if (!record_file.empty()) r.recorder_failure = children.recorder_failure();
  r.observer_failures = children.observer_failures();
  r.observer_reports = monitor.Snapshot().observer_reports;
  if (!record_file.empty() && fault.fault_log_ns > 0 && failures.empty() &&
      children.recorder_failure().empty()) {
    r.recording = CheckRecordingBeforeFault(record_file, fault.fault_log_ns, fault.fault_t_s,
                                            monitor.Snapshot().states);
  }
  // Lockstep, no fault, nothing behind imp_bridge (whose writers stand for the processes there):
  // every step of every per-step stream is in the file, from the first step on.
  if (!record_file.empty() && !o.wall() && plan.actions.empty() && BridgedComponents(o).empty() &&
      failures.empty() && children.recorder_failure().empty()) {
    const std::string short_streams = StepStreamsShort(record_file, steps);
    if (!short_streams.empty())
      r.recorder_failure = "steps missing from the file: " + short_streams;
  }
  phase = failures.empty() ? "done" : "failed";
  report(true);
  if (!failures.empty()) throw Error(failures);
  if (!lost.empty()) throw Error(lost);

  // Scored exactly as the in-process reproduction scores (joint_io's saturation on τ).
  const Observations seen = monitor.Snapshot();
  r.summary = {law, config.profile.name, ScoreControllerStates(config, seen.states, false).metrics};
  r.clock = o.clock;
  r.received = seen.states.size();
  r.expected = steps;
  r.diagnostics = seen.diagnostics;
  if (r.platform) {  // the processes have exited: their miss timelines are written
    const double deadline_s = qos.periodic.deadline
                                  ? std::chrono::duration<double>(*qos.periodic.deadline).count()
                                  : 2 * config.h_s;
    const runtime::AttributionRule rule = runtime::RuleFor(config.h_s, deadline_s, kProbePeriod_s);
    r.misses = AttributeRunMisses(prefix, seen.diagnostics, r.platform->pauses, rule, run_start_ns);
    const MissReport& m = *r.misses;
    std::fprintf(stderr,
                 "imp_run: deadline misses: %llu timed, %llu of them explained by host pauses "
                 "(>= %.0f us within %.1f ms before; %llu by pauses in which this kernel kept "
                 "the probe queued), %llu unexplained, %llu untimed\n",
                 static_cast<unsigned long long>(m.attribution.timed),
                 static_cast<unsigned long long>(m.attribution.explained),
                 1e-3 * static_cast<double>(rule.min_pause_ns),
                 1e-6 * static_cast<double>(rule.before_ns),
                 static_cast<unsigned long long>(m.attribution.explained_queued),
                 static_cast<unsigned long long>(m.attribution.unexplained()),
                 static_cast<unsigned long long>(m.untimed));
    for (const std::string& why : m.missing)
      std::fprintf(stderr, "imp_run: no miss timeline for %s\n", why.c_str());
  }
  r.steps_per_s = static_cast<double>(steps_run) / run_s;
  if (states != nullptr) *states = seen.states;
  r.refused_participants = transport::RefusedParticipants().count;
  return r;
}

/// imp_run --study: every design of the study under each of the --runs draws (design/run_files.h
/// writes what the processes read into LOGS/run_NNN/<design>_<law>/), each run's figures beside
/// the in-process run of the same draw, and the paired statistics of the distributed runs.
int RunStudyAcrossProcesses(const RunOptions& o, const Study& study, runtime::StopSignal& stop) {
  const std::vector<Design> designs = ExpandDesigns(study);
  StudyRuns s = MakeStudyRuns(designs, DrawRuns(study, o.runs, o.seed), o.clock);
  for (size_t r = 0; r < s.distributed.draws.size(); ++r) {
    const auto started = std::chrono::steady_clock::now();
    for (size_t d = 0; d < designs.size(); ++d) {
      const Draw& draw = s.distributed.draws[r];
      char folder[64];
      std::snprintf(folder, sizeof folder, "/run_%03zu/%zu_", r, d);
      RunOptions ro = o;
      ro.logs = o.logs + folder + LawName(designs[d].law);
      std::filesystem::create_directories(ro.logs);
      const RunFiles files = WriteRunFiles(study, designs[d], draw, static_cast<int>(r), ro.logs);
      ro.config = files.config;
      ro.laws = {designs[d].law};
      ro.all_laws = false;
      const SystemConfig config = LoadSystemConfig(files.config, "", LawName(designs[d].law));
      std::vector<msg::ControllerState> states;
      RunLaw(ro, config, FaultPlan{}, designs[d].law, stop, &states);
      s.distributed.runs[d][r] = FiguresFromStates(config, std::move(states));
      s.in_process[d][r] = MeasureRun(ConfigFor(study, designs[d], &draw));
      std::fprintf(
          stderr, "imp_run: run %zu/%zu %s: xi_L2 %.9g m, in-process %.9g m (%s)\n", r + 1,
          s.distributed.draws.size(), LawName(designs[d].law), s.distributed.runs[d][r].xi_L2_m,
          s.in_process[d][r].xi_L2_m,
          FiguresDifference(s.distributed.runs[d][r], s.in_process[d][r]) <= kIdenticalTolerance
              ? "identical"
              : "different");
    }
    s.seconds[r] = SecondsSince(started);
  }
  for (size_t d = 0; d < designs.size(); ++d)
    std::printf("%-4zu %s\n", d, DesignLabel(designs[d]).c_str());
  PrintMonteCarloTable(stdout, s.distributed);
  const std::string confirmation = ConfirmationLine(s);
  double total = 0;
  for (double t : s.seconds) total += t;
  std::printf("%s\n%zu runs x %zu designs across processes (%s) in %.1f s (%.1f s per run)\n",
              confirmation.c_str(), s.distributed.draws.size(), designs.size(), o.clock.c_str(),
              total, total / static_cast<double>(s.distributed.draws.size()));
  if (o.json) std::printf("%s\n", DumpJson(StudyRunsJson(s, o.study, o.seed)).c_str());
  const bool confirmed =
      o.clock != "lockstep" || IdenticalRuns(s) == static_cast<int>(s.distributed.draws.size());
  if (!confirmed) std::fprintf(stderr, "imp_run: %s\n", confirmation.c_str());
  return confirmed ? cli::kExitOk : cli::kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  runtime::StopSignal stop;  // first: every thread started later inherits its signal mask
  RunOptions o;
  const auto app = cli::MakeApp(
      "imp_run",
      "The main job of the distributed system: starts the five processes for the paper's "
      "experiment, runs it (with the faults asked for), scores it and prints the same table "
      "and JSON as imp_reproduce.");
  AddRunOptions(*app, o);
  if (const int status = cli::Parse(*app, argc, argv); status >= 0) return status;
  FaultPlan plan;
  Study study;
  try {
    if (!o.study.empty()) {  // its configuration, before the default --qos is taken beside it
      study = LoadStudy(o.study);
      if (!study.has_uncertainty)
        throw Error(o.study +
                    ": no uncertain: block drawing a quantity (coulomb_scale, "
                    "inertia_scale, wall_x_m, sensor_seed): nothing to draw per run");
      o.config = study.base.source;
      for (const Design& d : ExpandDesigns(study)) {
        const DesignViolation v = FindDesignViolation(d.law, d.gains);
        if (v.gain != nullptr)
          throw Error(o.study + ": design " + DesignLabel(d) + ": " + v.gain + v.problem +
                      " (the controller would refuse it)");
      }
    }
    CheckRunOptions(o);
    plan = ParseFaultPlan(o.faults);
  } catch (const Error& e) {
    return cli::UsageError("imp_run", e.what());
  }
  SystemConfig config;
  try {
    // Every law that will run is checked against the gains (eq. 33), as each process will.
    if (o.study.empty()) {
      for (Law law : o.laws) config = LoadSystemConfig(o.config, o.profile, LawName(law));
    } else {
      config = study.base;
    }
    contract::LoadQosProfile(o.qos, contract::ParseClockMode(o.clock), config.h_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imp_run: %s\n", e.what());
    return cli::kExitUsage;
  }
  std::unique_ptr<runtime::CpuIdlePoller> idle_poll;
  if (o.idle_poll && o.wall()) {
    idle_poll = std::make_unique<runtime::CpuIdlePoller>();
    std::fprintf(stderr, "imp_run: idle poll on %d CPUs (--idle-poll off to disable)\n",
                 idle_poll->cpus());
  }
  std::vector<RunSummary> runs;
  std::vector<std::string> json;
  std::string recorder_failures, observer_failures;
  try {
    CreateLogFolder(o);
    if (!o.study.empty()) return RunStudyAcrossProcesses(o, study, stop);
    for (Law law : o.laws) {
      RunRecord r = RunLaw(o, config, plan, law, stop);
      r.idle_poll_cpus = idle_poll ? idle_poll->cpus() : 0;
      runs.push_back(r.summary);
      if (r.recorder_failure && !r.recorder_failure->empty())
        recorder_failures += std::string(LawName(law)) + ": " + *r.recorder_failure + "\n";
      for (const auto& [name, what] : r.observer_failures) {
        if (name != "recorder") observer_failures += std::string(LawName(law)) + ": " + what + "\n";
      }
      json.push_back(RunJson(r).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imp_run: %s\n", e.what());
    return cli::kExitFailure;
  }
  PrintTable(stdout, runs);
  if (o.json) {
    for (const std::string& j : json) std::printf("%s\n", j.c_str());
  }
  // The control run is complete; what observed it (recording, live view, bridge) is not.
  if (!recorder_failures.empty() || !observer_failures.empty()) {
    std::fflush(stdout);
    if (!recorder_failures.empty())
      std::fprintf(stderr, "imp_run: the recording is incomplete: %s", recorder_failures.c_str());
    if (!observer_failures.empty())
      std::fprintf(stderr, "imp_run: an observer failed: %s", observer_failures.c_str());
    return cli::kExitFailure;
  }
  return cli::kExitOk;
}
