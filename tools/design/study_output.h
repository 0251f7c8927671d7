#pragma once
// What imp_design sweep writes: one CSV row per experiment, one JSON object with each design's
// verdict, nominal figures and Monte Carlo statistics (and the paired differences between
// designs), and a table on stdout.

#include <cstdio>
#include <string>
#include <vector>

#include "design/study_runner.h"
#include "imp/json/json.h"

namespace imp::tools {

/// "pd Kp=600 Kv=60 ..." (only the diagonal's first entry when both are equal).
std::string DesignLabel(const Design& d);

/// Header and one row per experiment: run "nominal" (as configured, with the check's verdict)
/// and 0..N−1 (the draws), numbers with 9 significant digits.
std::string StudyCsv(const StudyResult& result);

/// {"designs": [{"law", "label", "params", "gains", "check", "nominal", "monte_carlo"}],
/// "pairs": [{"a", "b", "difference": {metric: summary of a − b}}]} (the pairs only with runs).
Json StudyJson(const StudyResult& result, int runs, unsigned long long seed);

/// The designs' figures; with runs, mean, std and 95 % CI per design and per pair.
void PrintStudyTable(std::FILE* out, const StudyResult& result);

/// The Monte Carlo part of the table (result.draws not empty): the designs, their mean, std and
/// 95 % CI, and the paired differences. imp_run --study prints it for the distributed runs.
void PrintMonteCarloTable(std::FILE* out, const StudyResult& result);

/// {"all_finite", metric: {"n", "mean", "std", "ci95"}} of one design's runs.
Json MonteCarloJson(const std::vector<RunFigures>& runs);

/// [{"a", "b", "difference": {metric: summary of a − b}}] for every pair of designs.
Json PairsJson(const StudyResult& result);

/// {"ran", metric: value} of one experiment.
Json FiguresJson(const RunFigures& f);

/// The figures summarised and compared (xi_L2_m, xi_dot_L2_m_s, f_max_N, tau_peak_ratio, J_mean,
/// saturation_s), in that order.
std::vector<double RunFigures::*> SummarizedFigures();

}  // namespace imp::tools
