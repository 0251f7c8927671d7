#pragma once
// What imp_design sweep writes: one CSV row per experiment, one JSON object with each design's
// verdict, nominal figures and Monte Carlo statistics (and the paired differences between
// designs), and a table on stdout.

#include <cstdio>
#include <string>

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

}  // namespace imp::tools
