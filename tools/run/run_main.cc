// imp_run: the main job of the distributed system. Starts the five processes (plant,
// force_sensor, joint_io, trajectory_generator, impedance_controller) for the paper's
// experiment, waits until every one has matched its peers, sends the run command, carries out
// the fault plan, judges and scores the run, stops them, and prints the same table and JSON as
// imp_reproduce. Its parts: run_options (the command line), supervisor (the children),
// system_monitor (its DDS participant), fault_plan / fault_runner (the timed actions),
// fault_judge (the verdict), run_json (the report).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "experiment/run_report.h"
#include "experiment/system_config.h"
#include "imp/cli/app.h"
#include "imp/cli/data_dir.h"
#include "imp/contract/qos_profile.h"
#include "imp/error.h"
#include "imp/transport/refusals.h"
#include "run/fault_judge.h"
#include "run/fault_plan.h"
#include "run/fault_runner.h"
#include "run/live_child.h"
#include "run/recording_check.h"
#include "run/run_json.h"
#include "run/run_options.h"
#include "run/status_file.h"
#include "run/supervisor.h"
#include "run/system_launch.h"
#include "run/system_monitor.h"
#include "runtime/cpu_idle_poll.h"
#include "runtime/stall_probe.h"
#include "runtime/stop_signal.h"
#include "score/state_score.h"

namespace {

using namespace imp;
using namespace imp::tools;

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

/// One law from start to stop; throws imp::Error with the reason (and the failing process's
/// log) on failure.
RunRecord RunLaw(const RunOptions& o, const SystemConfig& config, const FaultPlan& plan, Law law,
                 runtime::StopSignal& stop) {
  const contract::QosProfile qos =
      contract::LoadQosProfile(o.qos, contract::ParseClockMode(o.clock), config.h_s);
  const auto steps = static_cast<std::uint64_t>(std::llround(config.duration_s / config.h_s));
  SystemMonitor monitor(o, qos, steps);
  const std::string bin = cli::ProgramDirectory(), prefix = o.logs + "/" + LawName(law) + "_";
  Supervisor children(SystemProcesses(o, law, bin), StopOrder(), stop);
  StatusFile status(o.status_file);
  std::string phase = "starting";
  const auto report = [&](bool force) {
    status.Update(phase, LawName(law), children.children(), monitor.Diagnostics(), force);
  };
  children.OnPoll([&] { report(false); });

  // Start-up: every process has matched its peers (Diagnostics mode >= ready).
  children.WaitUntil([&] { return monitor.AllReady(SystemComponents()); }, 60,
                     "waiting for every process to match its peers");
  // The recorder joins once the processes are ready, not before: its readers would otherwise
  // count as the peers a process waits for (the plant's "F/T reader" matched by the recorder
  // while the force sensor's is still being discovered, seen over a lossy link), and the run
  // starts only when it has matched every writer, so nothing of the run is missed.
  const std::string record_file = o.record.empty() ? "" : RecordingFile(o, law);
  if (!record_file.empty()) {
    std::vector<std::string> recorder_options = RecorderOptions(o);
    recorder_options.insert(recorder_options.end(), {"--law", LawName(law)});  // its metadata
    children.StartRecorder(bin + "/imp_record", recorder_options, record_file, o.record_compression,
                           prefix + "recorder.log");
    children.WaitUntil([&] { return children.RecorderReady(); }, 60,
                       "waiting for the recorder to match");
  }
  // The live view, like the recorder once the processes are ready; it only watches.
  std::unique_ptr<LiveChild> live;
  if (o.live) {
    live = std::make_unique<LiveChild>(
        bin + "/imp_live", RecorderOptions(o),
        std::vector<std::string>{"--bind", o.live_bind, "--port", std::to_string(o.live_port)},
        prefix + "live.log");
  }
  // Covers the run from its command to its end: a deadline missed while the machine itself
  // paused shows here as a late wake-up of a real-time thread.
  std::unique_ptr<runtime::StallProbe> stall_probe;
  if (o.stall_probe && o.wall())
    stall_probe = std::make_unique<runtime::StallProbe>(std::chrono::microseconds(500), 99);
  monitor.SendRun();
  phase = "running";
  report(true);
  const auto started = std::chrono::steady_clock::now();
  FaultRunner faults(plan, children, monitor,
                     [&](const std::string& name) { return prefix + name + "_restarted.log"; });
  children.WaitUntil(
      [&] {
        const double t = SecondsSince(started);
        faults.Step(t);
        // After a kill the run lasts duration_s of wall time: judged by ground truth.
        if (!plan.killed.empty()) return faults.Killed() && t >= config.duration_s;
        return faults.Done() && monitor.states_received() >= steps;
      },
      o.timeout_s + config.duration_s, "waiting for the task to finish");
  const double run_s = SecondsSince(started);

  RunRecord r;
  MeasureCosts(stall_probe.get(), children, r);
  std::fprintf(stderr, "imp_run: %s %s: %llu steps in %.2f s (%.0f steps/s)\n", LawName(law),
               o.clock.c_str(), static_cast<unsigned long long>(steps), run_s,
               static_cast<double>(steps) / run_s);
  // Judged by ground truth before the stop command changes any mode.
  r.verdict = JudgeFault(monitor.Snapshot(), faults.record());

  // End of task: every process freezes its counters and reports them, then all are stopped;
  // every process must exit 0 on SIGTERM.
  phase = "stopping";
  report(true);
  monitor.SendStop();
  std::vector<std::string> reporting = children.Running();  // those publishing Diagnostics
  for (const std::string& box : {kNetFtEmulator, kUdpImageEmulator})
    reporting.erase(std::remove(reporting.begin(), reporting.end(), box), reporting.end());
  children.WaitUntil([&] { return monitor.AllFinished(reporting); }, 30,
                     "waiting for the final diagnostics");
  const std::string failures = children.Stop();
  const FaultRecord& fault = faults.record();
  if (!record_file.empty()) r.recorder_failure = children.recorder_failure();
  if (!record_file.empty() && fault.fault_log_ns > 0 && failures.empty() &&
      children.recorder_failure().empty()) {
    r.recording = CheckRecordingBeforeFault(record_file, fault.fault_log_ns, fault.fault_t_s,
                                            monitor.Snapshot().states);
  }
  phase = failures.empty() ? "done" : "failed";
  report(true);
  if (!failures.empty()) throw Error(failures);

  // Scored exactly as the in-process reproduction scores (joint_io's saturation on τ).
  const Observations seen = monitor.Snapshot();
  r.summary = {law, config.profile.name, ScoreControllerStates(config, seen.states, false).metrics};
  r.clock = o.clock;
  r.received = seen.states.size();
  r.expected = steps;
  r.diagnostics = seen.diagnostics;
  r.steps_per_s = static_cast<double>(steps) / run_s;
  r.refused_participants = transport::RefusedParticipants().count;
  return r;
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
  try {
    CheckRunOptions(o);
    plan = ParseFaultPlan(o.faults);
  } catch (const Error& e) {
    return cli::UsageError("imp_run", e.what());
  }
  SystemConfig config;
  try {
    // Every law that will run is checked against the gains (eq. 33), as each process will.
    for (Law law : o.laws) config = LoadSystemConfig(o.config, o.profile, LawName(law));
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
  std::string recorder_failures;
  try {
    CreateLogFolder(o);
    for (Law law : o.laws) {
      RunRecord r = RunLaw(o, config, plan, law, stop);
      r.idle_poll_cpus = idle_poll ? idle_poll->cpus() : 0;
      runs.push_back(r.summary);
      if (r.recorder_failure && !r.recorder_failure->empty())
        recorder_failures += std::string(LawName(law)) + ": " + *r.recorder_failure + "\n";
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
  if (!recorder_failures.empty()) {  // the control run is complete, its recording is not
    std::fflush(stdout);
    std::fprintf(stderr, "imp_run: the recording is incomplete: %s", recorder_failures.c_str());
    return cli::kExitFailure;
  }
  return cli::kExitOk;
}
