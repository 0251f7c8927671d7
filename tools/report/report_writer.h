#pragma once
// The report of one or several recorded runs: the time series each figure plots (CSV), a
// summary for the plotting script (JSON), and the table of ‖ξ‖L2, ‖ξ̇‖L2 (29–30) and J (31) per
// law next to the paper's values (Markdown and HTML).

#include <map>
#include <string>
#include <vector>

#include "experiment/system_config.h"
#include "report/recorded_runs.h"
#include "score/state_score.h"

namespace imp::tools {

/// A scored run with where it came from.
struct ReportRun {
  std::string source;
  std::string law;  ///< Registry name of the law (as recorded).
  ScoredRun scored;
  double J_mean = 0;  ///< Time mean of J (31) over the run.
  /// "": combined with every run of its law; else only with those of the same group (imp_report
  /// --by-recording: the recording's name, to set runs of one law side by side).
  std::string group;
  /// How it was made and what else was recorded (RecordedRun's fields; empty when not recorded).
  std::map<std::string, std::string> provenance;
  std::map<std::string, double> rates_hz;
  std::vector<msg::JointState> joints;
  std::vector<double> latency_us;
  std::vector<DeadlinePoint> deadlines;
};

/// One figure of the report: its file in the report folder and its caption.
struct Figure {
  std::string file, caption;
};

/// The name runs are combined and listed under: the law's, or "LAW@GROUP" for a group.
std::string RunKey(const std::string& law, const std::string& group);

/// The five-run figures of one law (§4.3: "the RMS average of the impedance errors of five runs").
struct LawSummary {
  std::string law;    ///< Registry name.
  std::string group;  ///< The runs' group ("": all runs of the law).
  std::string key;    ///< RunKey(law, group): the table's and the summary's name of it.
  /// The registry's label ("Tanh-D (24)"), or the name if not registered; "GROUP: " before it.
  std::string label;
  int runs = 0;
  double xi_L2_m = 0, xi_dot_L2_m_s = 0;  ///< RMS average over the runs of (29), (30).
  double J_mean = 0;                      ///< Mean over the runs of the time mean of (31).
  double f_max_N = 0;                     ///< Largest contact force over the runs.
  Vec2 tau_peak_Nm = Vec2::Zero();        ///< Largest applied torque over the runs.
};

/// Groups runs by law (and group): registered laws in the registry's order, then any other in
/// order seen; the groups of one law in order seen.
std::vector<LawSummary> SummariseByLaw(const std::vector<ReportRun>& runs);

/// Writes `dir`/runs/<law>_<n>.csv (and _latency.csv, _deadlines.csv for wall runs),
/// summary.json, report.md and report.html (with the provenance of each recording and every
/// figure of Figures(runs)). `config_sha256` is that of the configuration given to imp_report
/// (compared with the recorded one; "" skips the comparison). Throws imp::Error naming the file
/// that cannot be written.
void WriteReport(const std::string& dir, const SystemConfig& config,
                 const std::vector<ReportRun>& runs, const std::string& config_sha256 = "");

/// The figures the plotting script renders for `runs`: the paper's Figs. 2–6, then the contact
/// zoom, per-law panels, V(t) and V̇(t), joint space and, if some run was made on the wall clock,
/// the latency CDF and the deadline-miss timeline.
std::vector<Figure> Figures(const std::vector<ReportRun>& runs);

/// "ideal", "rig": why the figures differ from the paper's, in one or two sentences
/// (docs/profiles.md); a pointer to docs/profiles.md for any other profile.
std::string DeviationNote(const std::string& profile);

}  // namespace imp::tools
