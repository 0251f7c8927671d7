#pragma once
// Presentation of runs: the comparison table beside the paper's values, one JSON object per
// run, and the CSV time series (with the index J of eq. 31).

#include <cstdio>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "imp/json/json.h"

namespace imp {

/// One scored run.
struct RunSummary {
  Law law;
  std::string profile;
  RunMetrics metrics;
};

/// The paper's five-run averages (§4.3): ‖ξ‖L2 [m], ‖ξ̇‖L2 [m/s].
struct PaperValues {
  double xi_L2_m, xi_dot_L2_m_s;
};
/// NaN for a law the paper did not run.
PaperValues PaperResult(const std::string& law);

void PrintTable(std::FILE* out, const std::vector<RunSummary>& runs);
/// {"law", "profile", "xi_L2_m", "xi_dot_L2_m_s", "f_max_N", "tau_peak_Nm", "tau_rms_Nm",
/// "x_final_m", "duration_s", "samples", "paper_xi_L2_m", "paper_xi_dot_L2_m_s"} in this order;
/// numbers round-trip exactly, so that runs can be compared bit for bit.
Json RunJson(const RunSummary& run);
/// RunJson as one line of text.
std::string ToJson(const RunSummary& run);
/// Writes the series; throws imp::Error if the file cannot be written.
void WriteSeriesCsv(const std::string& path, const std::vector<CycleRecord>& series,
                    const RunMetrics& metrics);

}  // namespace imp
