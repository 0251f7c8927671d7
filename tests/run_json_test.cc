// imp_run's per-run JSON: the reproduction's scores first and bit-identical, every key in its
// place, strings escaped (a reason with a quote or a backslash survives), the fault, platform
// and recording fields only when they mean something; read back as the tests read it.

#include "run/run_json.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/command.h"

namespace imp::tools {
namespace {

using Json = nlohmann::ordered_json;

RunRecord Record() {
  RunRecord r;
  r.summary.law = ParseLaw("tanhd");
  r.summary.profile = "ideal";
  RunMetrics& m = r.summary.metrics;
  m.xi_L2_m = 0.1 + 0.2;  // not short in decimal
  m.xi_dot_L2_m_s = 1.0 / 3.0;
  m.f_max_N = 12.5;
  m.tau_peak_Nm = Vec2(std::nextafter(100.0, 200.0), 4.25);
  m.samples = 4000;
  m.duration_s = 10;
  r.clock = "wall";
  r.received = 3998;
  r.expected = 4000;
  msg::Diagnostics jio, ctl;
  jio.deadline_missed = 3;
  jio.latency_p50_us = 210.5;
  jio.latency_p99_us = 400;
  jio.latency_max_us = 900;
  ctl.deadline_missed = 4;
  ctl.samples_rejected = 6;
  ctl.latency_p50_us = 120;
  r.diagnostics = {{"joint_io", jio}, {"impedance_controller", ctl}};
  r.steps_per_s = 399.87;
  r.idle_poll_cpus = 2;
  r.refused_participants = 5;
  r.usage = {{"plant", {1.5, 20.25}}, {"joint_io", {0.75, 18}}};
  r.verdict.joint_io_mode = 3;
  r.verdict.joint_io_reason = R"(safe stop at t=3.0 s: "quoted" and C:\path)";
  r.verdict.controller_mode = 2;
  r.verdict.safe_by = "joint_io";
  r.verdict.drop_m = 0.004;
  r.verdict.tau_max_Nm = {42, 3.5};
  return r;
}

TEST(RunJson, ScoresComeFirstBitIdenticalToTheReproductionsJson) {
  const RunRecord r = Record();
  const Json j = RunJson(r);
  const Json summary = Json::parse(ToJson(r.summary));
  auto it = j.begin();
  for (auto s = summary.begin(); s != summary.end(); ++s, ++it) {
    ASSERT_NE(it, j.end());
    EXPECT_EQ(it.key(), s.key());
    EXPECT_EQ(it.value(), s.value()) << s.key();
  }
  EXPECT_EQ(it.key(), "clock");
  EXPECT_EQ(j["xi_L2_m"].get<double>(), 0.1 + 0.2);  // exactly, not to 17 digits
  EXPECT_EQ(j["tau_peak_Nm"][0].get<double>(), std::nextafter(100.0, 200.0));
  const std::string line = j.dump();
  EXPECT_EQ(line.rfind("{\"law\":\"tanhd\"", 0), 0u) << line;  // deploy tests look for it
}

TEST(RunJson, TransportPlatformAndProcessFigures) {
  RunRecord r = Record();
  runtime::StallSummary p;
  p.cpus = 2;
  p.realtime_cpus = 2;
  p.late_over_1ms = 7;
  p.late_max_us = 1234.5;
  r.platform = p;
  const std::string line = RunJson(r).dump();
  EXPECT_EQ(test::JsonText(line, "clock"), "wall");
  EXPECT_EQ(test::JsonNumber(line, "received"), 3998);
  EXPECT_EQ(test::JsonNumber(line, "deadline_missed"), 7);  // summed over processes
  EXPECT_EQ(test::JsonNumber(line, "joint_io_deadline_missed"), 3);
  EXPECT_EQ(test::JsonNumber(line, "impedance_controller_deadline_missed"), 4);
  EXPECT_EQ(test::JsonNumber(line, "impedance_controller_samples_rejected"), 6);
  EXPECT_EQ(test::JsonNumber(line, "latency_p50_us"), 210.5);  // joint_io's loop latency
  EXPECT_EQ(test::JsonNumber(line, "wrench_latency_p50_us"), 120);
  EXPECT_EQ(test::JsonNumber(line, "steps_per_s"), 399.87);
  EXPECT_EQ(test::JsonNumber(line, "idle_poll_cpus"), 2);
  EXPECT_EQ(test::JsonNumber(line, "refused_participants"), 5);
  EXPECT_EQ(test::JsonNumber(line, "host_late_over_1ms"), 7);
  EXPECT_EQ(test::JsonNumber(line, "host_late_max_us"), 1234.5);
  EXPECT_NE(line.find("\"host_probe_realtime\":true"), std::string::npos) << line;
  EXPECT_EQ(test::JsonNumber(line, "plant_cpu_s"), 1.5);
  EXPECT_EQ(test::JsonNumber(line, "joint_io_peak_rss_mib"), 18);
  p.realtime_cpus = 1;
  r.platform = p;
  EXPECT_EQ(RunJson(r)["host_probe_realtime"], false);
}

TEST(RunJson, NoPlatformFiguresWithoutTheProbe) {
  const Json j = RunJson(Record());
  EXPECT_FALSE(j.contains("host_late_max_us"));
  EXPECT_FALSE(j.contains("host_probe_realtime"));
}

TEST(RunJson, AReasonWithQuoteAndBackslashSurvives) {
  const RunRecord r = Record();
  const std::string line = RunJson(r).dump();
  EXPECT_EQ(Json::parse(line)["joint_io_reason"], r.verdict.joint_io_reason);
  EXPECT_NE(line.find(R"(\"quoted\" and C:\\path)"), std::string::npos) << line;
}

TEST(RunJson, VerdictWithoutAFaultHasNoFaultFields) {
  const std::string line = RunJson(Record()).dump();
  EXPECT_EQ(test::JsonNumber(line, "joint_io_mode"), 3);
  EXPECT_EQ(test::JsonNumber(line, "controller_mode"), 2);
  EXPECT_EQ(test::JsonText(line, "safe_by"), "joint_io");
  EXPECT_EQ(test::JsonNumber(line, "safe_drop_m"), 0.004);
  EXPECT_EQ(test::JsonNumber(line, "truth_tau_max_Nm", 1), 3.5);
  EXPECT_EQ(line.find("fault_"), std::string::npos) << line;
  EXPECT_EQ(line.find("rearm"), std::string::npos) << line;
  EXPECT_EQ(line.find("recording_"), std::string::npos) << line;
}

TEST(RunJson, FaultAndRecordingFields) {
  RunRecord r = Record();
  FaultVerdict& v = r.verdict;
  v.fault = true;
  v.fault_at_s = 3.0025;
  v.fault_window_s = 0.02;
  v.safe_after_s = 0.0075;
  v.rearm_at_s = -1;
  v.joint_io_rearmed_at_s = -1;
  v.xi_max_after_rearm_m = -1;
  r.recording = RecordingBeforeFault{5, 1200, 0};
  const std::string line = RunJson(r).dump();
  EXPECT_EQ(test::JsonNumber(line, "fault_at_s"), 3.0025);
  EXPECT_EQ(test::JsonNumber(line, "fault_window_s"), 0.02);
  EXPECT_EQ(test::JsonNumber(line, "fault_drop_m"), 0.004);
  EXPECT_EQ(test::JsonNumber(line, "fault_tau_max_Nm", 0), 42);
  EXPECT_EQ(test::JsonNumber(line, "fault_tau_max_Nm", 1), 3.5);
  EXPECT_EQ(test::JsonNumber(line, "fault_safe_after_s"), 0.0075);
  EXPECT_EQ(test::JsonNumber(line, "rearm_at_s"), -1);
  EXPECT_EQ(test::JsonNumber(line, "joint_io_mode_before_rearm"), -1);
  EXPECT_EQ(test::JsonNumber(line, "xi_max_after_rearm_m"), -1);
  EXPECT_EQ(test::JsonNumber(line, "recording_streams_before_fault"), 5);
  EXPECT_EQ(test::JsonNumber(line, "recording_states_before_fault"), 1200);
  EXPECT_EQ(test::JsonNumber(line, "recording_gaps_before_fault"), 0);
}

// With --record: "recorder_failure", "" while it recorded to the end, else how it ended; without,
// no such key. The plant's final mode and reason come with the other processes'.
TEST(RunJson, RecorderFailureAndThePlantsReason) {
  RunRecord r = Record();
  EXPECT_FALSE(RunJson(r).contains("recorder_failure"));
  r.recorder_failure = "";
  EXPECT_EQ(RunJson(r).at("recorder_failure"), "");
  r.recorder_failure = "recorder ended early (killed by signal 9); last lines of x:\n";
  EXPECT_EQ(RunJson(r).at("recorder_failure"), *r.recorder_failure);
  // Every other failed observer under NAME_failure (the recorder's stays recorder_failure), and
  // imp_run's Diagnostics about them as received back.
  EXPECT_FALSE(RunJson(r).contains("observers_in_diagnostics"));
  r.observer_failures = {{"recorder", "recorder ended early (killed by signal 9)"},
                         {"live", "live view ended during the run (killed by signal 9); see y"},
                         {"bridge", "bridge (pid 7) ended during the run"}};
  r.observer_reports = {{"live", "observer failed: live view ended during the run"}};
  EXPECT_EQ(RunJson(r).at("live_failure"), r.observer_failures[1].second);
  EXPECT_EQ(RunJson(r).at("bridge_failure"), r.observer_failures[2].second);
  EXPECT_EQ(RunJson(r).at("recorder_failure"), *r.recorder_failure);
  EXPECT_EQ(RunJson(r).at("observers_in_diagnostics").at("live"), r.observer_reports["live"]);
  r.verdict.plant_mode = 3;
  r.verdict.plant_reason = "safe stop at t=3.0400 s: amplifier command watchdog";
  EXPECT_EQ(RunJson(r).at("plant_mode"), 3);
  EXPECT_EQ(RunJson(r).at("plant_reason"), r.verdict.plant_reason);
}

}  // namespace
}  // namespace imp::tools
