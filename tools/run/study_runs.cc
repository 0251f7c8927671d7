#include "run/study_runs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "score/state_score.h"
#include "wire/convert.h"

namespace imp::tools {

RunFigures FiguresFromStates(const SystemConfig& config, std::vector<msg::ControllerState> states) {
  std::stable_sort(states.begin(), states.end(),
                   [](const auto& a, const auto& b) { return a.answered_seq < b.answered_seq; });
  FiguresAccumulator figures(config.h_s, config.joint_io.tau_limit_Nm);
  for (const msg::ControllerState& s : states) {
    figures.Add(wire::ToVec2(s.xi_m), wire::ToVec2(s.x_d_m) - wire::ToVec2(s.x_fe_m),
                wire::ToVec2(s.f_e_N), wire::ToVec2(s.tau_Nm));
  }
  return figures.Result(ScoreControllerStates(config, std::move(states), false).metrics);
}

double FiguresDifference(const RunFigures& a, const RunFigures& b) {
  if (a.ran != b.ran) return INFINITY;
  double largest = 0;
  for (double RunFigures::*field : SummarizedFigures()) {
    const double x = a.*field, y = b.*field;
    if (std::isnan(x) && std::isnan(y)) continue;
    if (x == y) continue;  // also equal infinities
    const double scale = std::max(std::abs(x), std::abs(y));
    const double d = std::abs(x - y) / scale;
    largest = std::max(largest, std::isnan(d) ? INFINITY : d);
  }
  return largest;
}

StudyRuns MakeStudyRuns(const std::vector<Design>& designs, const std::vector<Draw>& draws,
                        const std::string& clock) {
  StudyRuns s;
  s.distributed.designs = designs;
  s.distributed.draws = draws;
  s.distributed.verdicts.resize(designs.size());
  s.distributed.nominal.resize(designs.size());
  s.distributed.runs.assign(designs.size(), std::vector<RunFigures>(draws.size()));
  s.in_process = s.distributed.runs;
  s.seconds.assign(draws.size(), 0.0);
  s.clock = clock;
  return s;
}

int IdenticalRuns(const StudyRuns& s) {
  int identical = 0;
  for (size_t r = 0; r < s.distributed.draws.size(); ++r) {
    bool same = true;
    for (size_t d = 0; d < s.distributed.designs.size(); ++d)
      same = same &&
             FiguresDifference(s.distributed.runs[d][r], s.in_process[d][r]) <= kIdenticalTolerance;
    identical += same ? 1 : 0;
  }
  return identical;
}

double LargestDifference(const StudyRuns& s) {
  double largest = 0;
  for (size_t d = 0; d < s.distributed.designs.size(); ++d)
    for (size_t r = 0; r < s.distributed.draws.size(); ++r)
      largest = std::max(largest, FiguresDifference(s.distributed.runs[d][r], s.in_process[d][r]));
  return largest;
}

std::string ConfirmationLine(const StudyRuns& s) {
  const int n = static_cast<int>(s.distributed.draws.size()), same = IdenticalRuns(s);
  char b[256];
  if (s.clock == "lockstep") {
    std::snprintf(b, sizeof b,
                  "%s: %d of %d runs identical to in-process (largest relative difference %.3g, "
                  "tolerance %.0e)",
                  same == n ? "confirmed" : "NOT confirmed", same, n, LargestDifference(s),
                  kIdenticalTolerance);
  } else {
    std::snprintf(b, sizeof b,
                  "wall clock: %d of %d runs identical to in-process (largest relative difference "
                  "%.3g; only lockstep is expected to be)",
                  same, n, LargestDifference(s));
  }
  return b;
}

Json StudyRunsJson(const StudyRuns& s, const std::string& study, unsigned long long seed) {
  const StudyResult& r = s.distributed;
  Json j;
  j["study"] = study;
  j["runs"] = r.draws.size();
  j["seed"] = seed;
  j["clock"] = s.clock;
  j["designs"] = Json::array();
  for (size_t d = 0; d < r.designs.size(); ++d) {
    Json e;
    e["label"] = DesignLabel(r.designs[d]);
    e["law"] = r.designs[d].law.name;
    e["params"] = r.designs[d].law.potential ? r.designs[d].law.potential->Parameters() : "";
    e["monte_carlo"] = MonteCarloJson(r.runs[d]);
    e["in_process_monte_carlo"] = MonteCarloJson(s.in_process[d]);
    j["designs"].push_back(e);
  }
  j["pairs"] = PairsJson(r);
  const int same = IdenticalRuns(s);
  j["in_process"] = {
      {"identical_runs", same},
      {"runs", r.draws.size()},
      {"largest_difference", LargestDifference(s)},
      {"tolerance", kIdenticalTolerance},
      {"confirmed", s.clock == "lockstep" && same == static_cast<int>(r.draws.size())}};
  j["per_run"] = Json::array();
  double total = 0;
  for (size_t k = 0; k < r.draws.size(); ++k) {
    const Draw& w = r.draws[k];
    Json run;
    run["run"] = k;
    run["coulomb_scale"] = {w.coulomb_scale(0), w.coulomb_scale(1)};
    run["inertia_scale"] = {w.inertia_scale(0), w.inertia_scale(1)};
    run["wall_x_m"] = w.wall_x_m;
    run["sensor_seed"] = w.sensor_seed;
    run["seconds"] = s.seconds[k];
    total += s.seconds[k];
    run["designs"] = Json::array();
    for (size_t d = 0; d < r.designs.size(); ++d) {
      run["designs"].push_back(
          {{"distributed", FiguresJson(r.runs[d][k])},
           {"in_process", FiguresJson(s.in_process[d][k])},
           {"difference", FiguresDifference(r.runs[d][k], s.in_process[d][k])}});
    }
    j["per_run"].push_back(run);
  }
  j["seconds_per_run"] = r.draws.empty() ? 0.0 : total / r.draws.size();
  return j;
}

}  // namespace imp::tools
