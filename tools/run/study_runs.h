#pragma once
// imp_run --study STUDY --runs N --seed S: a Monte Carlo study of imp_design sweep confirmed
// across processes. Run i of every design gets draw i of DrawRuns (the same draws as imp_design
// sweep with the same seed) through the files of design/run_files.h; its ControllerStates give
// the same figures as the in-process run, and the laws are compared paired as in the sweep.
// These are the parts without DDS; run_main.cc runs the processes.

#include <string>
#include <vector>

#include "design/study_output.h"
#include "design/study_runner.h"
#include "experiment/system_config.h"
#include "imp/contract/messages.h"

namespace imp::tools {

/// The figures of one distributed run from its ControllerStates (any order: sorted by
/// answered_seq), scored as imp_run scores a run and, beyond, as the sweep does (τ as commanded).
RunFigures FiguresFromStates(const SystemConfig& config, std::vector<msg::ControllerState> states);

/// Differences below this (relative to the larger magnitude) count as identical figures.
inline constexpr double kIdenticalTolerance = 1e-12;

/// The largest relative difference |a − b| / max(|a|, |b|) over the summarised figures (0 when
/// both are 0 or both NaN; infinite when one ran and the other did not).
double FiguresDifference(const RunFigures& a, const RunFigures& b);

/// A study run across processes: the distributed figures and, per (design, run), the in-process
/// ones of the same draw.
struct StudyRuns {
  StudyResult distributed;  ///< designs, draws, runs[design][run] (no nominal runs, no check).
  std::vector<std::vector<RunFigures>> in_process;  ///< [design][run]
  std::vector<double> seconds;                      ///< Wall time per (run, all designs).
  std::string clock;                                ///< lockstep or wall
};

/// An empty StudyRuns for `designs` × `draws` (unchecked verdicts, nominal runs not run).
StudyRuns MakeStudyRuns(const std::vector<Design>& designs, const std::vector<Draw>& draws,
                        const std::string& clock);

/// Runs whose every design is identical to in-process (FiguresDifference <= tolerance).
int IdenticalRuns(const StudyRuns& s);
/// The largest FiguresDifference over every (design, run).
double LargestDifference(const StudyRuns& s);

/// "confirmed: N of N runs identical to in-process ..." (lockstep) or the wall-clock comparison.
std::string ConfirmationLine(const StudyRuns& s);

/// {"study", "runs", "seed", "clock", "designs": [{label, law, params, monte_carlo}], "pairs",
/// "in_process": {"identical_runs", "runs", "largest_difference", "confirmed"}, "per_run": [...],
/// "seconds_per_run"}.
Json StudyRunsJson(const StudyRuns& s, const std::string& study, unsigned long long seed);

}  // namespace imp::tools
