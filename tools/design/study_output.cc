#include "design/study_output.h"

#include <cmath>
#include <sstream>

#include "design/paired_stats.h"

namespace imp::tools {
namespace {

// The figures summarised over runs and compared in pairs (all but the saturation flag).
struct Metric {
  const char* name;
  double RunFigures::*field;
};
constexpr Metric kMetrics[] = {
    {"xi_L2_m", &RunFigures::xi_L2_m}, {"xi_dot_L2_m_s", &RunFigures::xi_dot_L2_m_s},
    {"f_max_N", &RunFigures::f_max_N}, {"tau_peak_ratio", &RunFigures::tau_peak_ratio},
    {"J_mean", &RunFigures::J_mean},   {"saturation_s", &RunFigures::saturation_s}};

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

std::vector<double> Values(const std::vector<RunFigures>& runs, double RunFigures::*field) {
  std::vector<double> v;
  for (const RunFigures& r : runs) v.push_back(r.*field);
  return v;
}

bool AllFinite(const std::vector<RunFigures>& runs) {
  for (const RunFigures& r : runs)
    if (!r.finite) return false;
  return !runs.empty();
}

Json SummaryJson(const SampleSummary& s) {
  return {{"n", s.n}, {"mean", s.mean}, {"std", s.std}, {"ci95", {s.ci_low, s.ci_high}}};
}

}  // namespace

std::string DesignLabel(const Design& d) {
  std::ostringstream s;
  s << d.law.name;
  const std::pair<const char*, const Mat2*> gains[] = {{"Kp", &d.gains.Kp},
                                                       {"Kv", &d.gains.Kv},
                                                       {"Kd", &d.gains.Kd},
                                                       {"Bd", &d.gains.Bd},
                                                       {"Md", &d.gains.Md}};
  for (const auto& [name, g] : gains) {
    s << ' ' << name << '=' << (*g)(0, 0);
    if ((*g)(1, 1) != (*g)(0, 0)) s << ',' << (*g)(1, 1);
  }
  return s.str();
}

std::string StudyCsv(const StudyResult& result) {
  std::ostringstream s;
  s << "design,law,params,Kp1,Kp2,Kv1,Kv2,Kd1,Kd2,Bd1,Bd2,Md1,Md2,run,coulomb_scale1,"
       "coulomb_scale2,inertia_scale1,inertia_scale2,wall_x_m,sensor_seed,ran";
  for (const Metric& m : kMetrics) s << ',' << m.name;
  s << ",check,h_max_s,failed\n";
  for (size_t d = 0; d < result.designs.size(); ++d) {
    const Design& design = result.designs[d];
    const Verdict& v = result.verdicts[d];
    const auto row = [&](const std::string& run, const Draw* draw, const RunFigures& f) {
      s << d << ',' << design.law.name << ",\""
        << (design.law.potential ? design.law.potential->Parameters() : "") << '"';
      for (const Mat2* g : {&design.gains.Kp, &design.gains.Kv, &design.gains.Kd, &design.gains.Bd,
                            &design.gains.Md})
        s << ',' << Num((*g)(0, 0)) << ',' << Num((*g)(1, 1));
      s << ',' << run;
      if (draw != nullptr) {
        s << ',' << Num(draw->coulomb_scale(0)) << ',' << Num(draw->coulomb_scale(1)) << ','
          << Num(draw->inertia_scale(0)) << ',' << Num(draw->inertia_scale(1)) << ','
          << Num(draw->wall_x_m) << ',' << draw->sensor_seed;
      } else {
        s << ",,,,,,";
      }
      s << ',' << (f.ran ? 1 : 0);
      for (const Metric& m : kMetrics) s << ',' << Num(f.*m.field);
      s << ','
        << (!v.checked ? "skipped"
            : v.pass   ? "pass"
                       : "FAIL")
        << ',' << Num(v.h_max_s) << ",\"" << v.failed << "\"\n";
    };
    row("nominal", nullptr, result.nominal[d]);
    for (size_t r = 0; r < result.draws.size(); ++r)
      row(std::to_string(r), &result.draws[r], result.runs[d][r]);
  }
  return s.str();
}

Json StudyJson(const StudyResult& result, int runs, unsigned long long seed) {
  Json j;
  j["runs"] = runs;
  j["seed"] = seed;
  j["designs"] = Json::array();
  for (size_t d = 0; d < result.designs.size(); ++d) {
    const Design& design = result.designs[d];
    Json e;
    e["label"] = DesignLabel(design);
    e["law"] = design.law.name;
    e["params"] = design.law.potential ? design.law.potential->Parameters() : "";
    e["check"] = {{"checked", result.verdicts[d].checked},
                  {"pass", result.verdicts[d].pass},
                  {"failed", result.verdicts[d].failed},
                  {"h_max_s", result.verdicts[d].h_max_s}};
    e["nominal"] = FiguresJson(result.nominal[d]);
    if (!result.draws.empty()) e["monte_carlo"] = MonteCarloJson(result.runs[d]);
    j["designs"].push_back(e);
  }
  j["pairs"] = result.draws.empty() ? Json::array() : PairsJson(result);
  return j;
}

Json MonteCarloJson(const std::vector<RunFigures>& runs) {
  Json mc;
  mc["all_finite"] = AllFinite(runs);
  for (const Metric& m : kMetrics) mc[m.name] = SummaryJson(Summarize(Values(runs, m.field)));
  return mc;
}

Json PairsJson(const StudyResult& result) {
  Json pairs = Json::array();
  for (size_t a = 0; a < result.designs.size(); ++a) {
    for (size_t b = a + 1; b < result.designs.size(); ++b) {
      Json p;
      p["a"] = a;
      p["b"] = b;
      for (const Metric& m : kMetrics) {
        p["difference"][m.name] = SummaryJson(SummarizePairedDifference(
            Values(result.runs[a], m.field), Values(result.runs[b], m.field)));
      }
      pairs.push_back(p);
    }
  }
  return pairs;
}

Json FiguresJson(const RunFigures& f) {
  Json j;
  j["ran"] = f.ran;
  for (const Metric& m : kMetrics) j[m.name] = f.*m.field;
  return j;
}

std::vector<double RunFigures::*> SummarizedFigures() {
  std::vector<double RunFigures::*> fields;
  for (const Metric& m : kMetrics) fields.push_back(m.field);
  return fields;
}

void PrintStudyTable(std::FILE* out, const StudyResult& result) {
  std::fprintf(out, "%-4s %-44s %-5s %10s %10s %9s %7s %8s %7s\n", "#", "design", "check",
               "xi_L2_m", "xidot_L2", "f_max_N", "tau/lim", "J_mean", "sat_s");
  for (size_t d = 0; d < result.designs.size(); ++d) {
    const RunFigures& f = result.nominal[d];
    std::fprintf(out, "%-4zu %-44s %-5s %10.6f %10.6f %9.3f %7.3f %8.5f %7.3f\n", d,
                 DesignLabel(result.designs[d]).c_str(),
                 !result.verdicts[d].checked ? "-"
                 : result.verdicts[d].pass   ? "pass"
                                             : "FAIL",
                 f.xi_L2_m, f.xi_dot_L2_m_s, f.f_max_N, f.tau_peak_ratio, f.J_mean, f.saturation_s);
  }
  if (result.draws.empty()) return;
  std::fprintf(out, "\n");
  PrintMonteCarloTable(out, result);
}

void PrintMonteCarloTable(std::FILE* out, const StudyResult& result) {
  std::fprintf(out, "Monte Carlo, %zu runs (mean, std, 95 %% CI of the mean):\n",
               result.draws.size());
  const Metric shown[] = {kMetrics[0], kMetrics[1], kMetrics[4]};
  for (size_t d = 0; d < result.designs.size(); ++d) {
    for (const Metric& m : shown) {
      const SampleSummary s = Summarize(Values(result.runs[d], m.field));
      std::fprintf(out, "  %-4zu %-14s %.6g  std %.3g  [%.6g, %.6g]\n", d, m.name, s.mean, s.std,
                   s.ci_low, s.ci_high);
    }
  }
  std::fprintf(out, "Paired differences a - b (same draws):\n");
  for (size_t a = 0; a < result.designs.size(); ++a) {
    for (size_t b = a + 1; b < result.designs.size(); ++b) {
      for (const Metric& m : shown) {
        const SampleSummary s = SummarizePairedDifference(Values(result.runs[a], m.field),
                                                          Values(result.runs[b], m.field));
        std::fprintf(out, "  %zu - %zu %-14s %+.4g  std %.3g  [%+.4g, %+.4g] (%+.2f %% of b)\n", a,
                     b, m.name, s.mean, s.std, s.ci_low, s.ci_high,
                     100.0 * s.mean / Summarize(Values(result.runs[b], m.field)).mean);
      }
    }
  }
}

}  // namespace imp::tools
