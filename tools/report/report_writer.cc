#include "report/report_writer.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <utility>

#include "experiment/run_report.h"
#include "imp/error.h"
#include "imp/json/json.h"
#include "imp/potential_registry.h"

namespace imp::tools {
namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

File Open(const std::string& path) {
  File f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw Error(path + ": cannot write: " + std::strerror(errno));
  return f;
}

void Close(File f, const std::string& path) {
  if (std::ferror(f.get()) != 0 || std::fclose(f.release()) != 0) {
    throw Error(path + ": error while writing");
  }
}

std::string CsvName(const ReportRun& run, int n) {
  return "runs/" + RunKey(run.law, run.group) + "_" + std::to_string(n) + ".csv";
}

void WriteRunCsv(const std::string& path, const ScoredRun& run) {
  File f = Open(path);
  std::fprintf(f.get(),
               "t_s,x_m,y_m,x_d_m,y_d_m,x_fe_m,y_fe_m,xi_x_m,xi_y_m,xi_dot_x_m_s,xi_dot_y_m_s,"
               "f_x_N,f_y_N,tau1_Nm,tau2_Nm,J,mode\n");
  for (const ScoredSample& s : run.series) {
    std::fprintf(f.get(),
                 "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
                 "%.9g,%u\n",
                 s.t_s, s.x_m(0), s.x_m(1), s.x_d_m(0), s.x_d_m(1), s.x_fe_m(0), s.x_fe_m(1),
                 s.xi_m(0), s.xi_m(1), s.xi_dot_m_s(0), s.xi_dot_m_s(1), s.f_e_N(0), s.f_e_N(1),
                 s.tau_Nm(0), s.tau_Nm(1), s.J, s.mode);
  }
  Close(std::move(f), path);
}

void WriteSummaryJson(const std::string& path, const SystemConfig& config,
                      const std::vector<ReportRun>& runs, const std::vector<LawSummary>& laws) {
  Json summary;
  summary["wall_x_m"] = config.plant.wall.point_m(0);
  summary["tau_limit_Nm"] = {config.joint_io.tau_limit_Nm(0), config.joint_io.tau_limit_Nm(1)};
  summary["runs"] = Json::array();
  std::map<std::string, int> count;
  for (const ReportRun& r : runs) {
    const RunMetrics& m = r.scored.metrics;
    Json run;
    run["law"] = RunKey(r.law, r.group);
    run["source"] = r.source;
    run["csv"] = CsvName(r, ++count[RunKey(r.law, r.group)]);
    run["xi_L2_m"] = m.xi_L2_m;
    run["xi_dot_L2_m_s"] = m.xi_dot_L2_m_s;
    run["J_mean"] = r.J_mean;
    run["f_max_N"] = m.f_max_N;
    summary["runs"].push_back(std::move(run));
  }
  summary["laws"] = Json::array();
  for (const LawSummary& l : laws) {
    const PaperValues p = PaperResult(l.law);
    Json law;
    law["law"] = l.key;
    law["label"] = l.label;
    law["runs"] = l.runs;
    law["xi_L2_m"] = l.xi_L2_m;
    law["xi_dot_L2_m_s"] = l.xi_dot_L2_m_s;
    law["J_mean"] = l.J_mean;
    law["paper_xi_L2_m"] = p.xi_L2_m;
    law["paper_xi_dot_L2_m_s"] = p.xi_dot_L2_m_s;
    summary["laws"].push_back(std::move(law));
  }
  File f = Open(path);
  std::fprintf(f.get(), "%s\n", DumpJson(summary, 2).c_str());
  Close(std::move(f), path);
}

// One row per law: the figures, the paper's, and their ratio.
struct Row {
  std::string cells[9];
};

std::vector<Row> TableRows(const std::vector<LawSummary>& laws) {
  std::vector<Row> rows;
  char b[9][64];
  for (const LawSummary& l : laws) {
    const PaperValues p = PaperResult(l.law);
    std::snprintf(b[0], 64, "%s", l.key.c_str());
    std::snprintf(b[1], 64, "%d", l.runs);
    std::snprintf(b[2], 64, "%.4f", l.xi_L2_m);
    std::snprintf(b[3], 64, "%.4f", p.xi_L2_m);
    std::snprintf(b[4], 64, "%.4f", l.xi_dot_L2_m_s);
    std::snprintf(b[5], 64, "%.4f", p.xi_dot_L2_m_s);
    std::snprintf(b[6], 64, "%.4g", l.J_mean);
    std::snprintf(b[7], 64, "%.2f", l.f_max_N);
    std::snprintf(b[8], 64, "%.2f / %.2f", l.tau_peak_Nm(0), l.tau_peak_Nm(1));
    Row r;
    for (int i = 0; i < 9; ++i) r.cells[i] = b[i];
    rows.push_back(r);
  }
  return rows;
}

const char* const kHeadings[9] = {"law",    "runs",          "‖ξ‖L2 [m]",
                                  "paper",  "‖ξ̇‖L2 [m/s]",   "paper",
                                  "mean J", "max ‖f_e‖ [N]", "peak τ1 / τ2 [N·m]"};

void WriteMarkdown(const std::string& path, const std::vector<LawSummary>& laws,
                   std::size_t run_count) {
  File f = Open(path);
  std::FILE* o = f.get();
  std::fprintf(o,
               "# Impedance control report\n\n%zu run(s). ‖ξ‖L2 and ‖ξ̇‖L2 (eqs. 29–30) are RMS "
               "averages over the runs of each law, as in §4.3 of the paper; mean J is the time "
               "mean of eq. (31) averaged over the runs.\n\n|",
               run_count);
  for (const char* h : kHeadings) std::fprintf(o, " %s |", h);
  std::fprintf(o, "\n|");
  for (int i = 0; i < 9; ++i) std::fprintf(o, "---|");
  std::fprintf(o, "\n");
  for (const Row& r : TableRows(laws)) {
    std::fprintf(o, "|");
    for (const std::string& c : r.cells) std::fprintf(o, " %s |", c.c_str());
    std::fprintf(o, "\n");
  }
  std::fprintf(o, "\n");
  const char* const captions[] = {"Fig. 2: trajectory on the x–y plane",
                                  "Fig. 3: impedance error and its derivative",
                                  "Fig. 4: interaction forces", "Fig. 5: applied joint torques",
                                  "Fig. 6: interaction performance index J (31)"};
  for (std::size_t i = 0; i < FigureFiles().size(); ++i) {
    std::fprintf(o, "![%s](%s)\n\n", captions[i], FigureFiles()[i].c_str());
  }
  Close(std::move(f), path);
}

void WriteHtml(const std::string& path, const std::vector<LawSummary>& laws,
               std::size_t run_count) {
  File f = Open(path);
  std::FILE* o = f.get();
  std::fprintf(o,
               "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Impedance control "
               "report</title>\n<style>body{font-family:sans-serif;max-width:60em;margin:auto}"
               "table{border-collapse:collapse}td,th{border:1px solid #999;padding:.2em .6em;"
               "text-align:right}img{max-width:100%%}</style></head><body>\n"
               "<h1>Impedance control report</h1>\n<p>%zu run(s); ‖ξ‖L2, ‖ξ̇‖L2: RMS average "
               "over the runs of each law (eqs. 29–30); J: time mean of eq. (31).</p>\n"
               "<table><tr>",
               run_count);
  for (const char* h : kHeadings) std::fprintf(o, "<th>%s</th>", h);
  std::fprintf(o, "</tr>\n");
  for (const Row& r : TableRows(laws)) {
    std::fprintf(o, "<tr>");
    for (const std::string& c : r.cells) std::fprintf(o, "<td>%s</td>", c.c_str());
    std::fprintf(o, "</tr>\n");
  }
  std::fprintf(o, "</table>\n");
  for (const std::string& fig : FigureFiles()) {
    std::fprintf(o, "<p><img src=\"%s\" alt=\"%s\"></p>\n", fig.c_str(), fig.c_str());
  }
  std::fprintf(o, "</body></html>\n");
  Close(std::move(f), path);
}

}  // namespace

const std::vector<std::string>& FigureFiles() {
  static const std::vector<std::string> files = {"fig2_xy.png", "fig3_impedance_error.png",
                                                 "fig4_forces.png", "fig5_torques.png",
                                                 "fig6_index.png"};
  return files;
}

std::string RunKey(const std::string& law, const std::string& group) {
  return group.empty() ? law : law + "@" + group;
}

std::vector<LawSummary> SummariseByLaw(const std::vector<ReportRun>& runs) {
  std::vector<std::string> laws_seen;
  for (const LawEntry& e : RegisteredLaws()) laws_seen.push_back(e.name);
  for (const ReportRun& r : runs) {
    if (std::find(laws_seen.begin(), laws_seen.end(), r.law) == laws_seen.end())
      laws_seen.push_back(r.law);
  }
  std::vector<const ReportRun*> order;  // the first run of each key, in the table's order
  for (const std::string& law : laws_seen) {
    for (const ReportRun& r : runs) {
      const auto same = [&](const ReportRun* o) { return o->law == law && o->group == r.group; };
      if (r.law == law && std::none_of(order.begin(), order.end(), same)) order.push_back(&r);
    }
  }
  std::vector<LawSummary> laws;
  for (const ReportRun* first : order) {
    LawSummary s;
    s.law = first->law;
    s.group = first->group;
    s.key = RunKey(s.law, s.group);
    const LawEntry* entry = FindLaw(s.law);
    s.label = (s.group.empty() ? "" : s.group + ": ") + (entry != nullptr ? entry->label : s.law);
    double xi_sq = 0, xi_dot_sq = 0;
    for (const ReportRun& r : runs) {
      if (r.law != s.law || r.group != s.group) continue;
      const RunMetrics& m = r.scored.metrics;
      ++s.runs;
      xi_sq += m.xi_L2_m * m.xi_L2_m;
      xi_dot_sq += m.xi_dot_L2_m_s * m.xi_dot_L2_m_s;
      s.J_mean += r.J_mean;
      s.f_max_N = std::max(s.f_max_N, m.f_max_N);
      s.tau_peak_Nm = s.tau_peak_Nm.cwiseMax(m.tau_peak_Nm);
    }
    s.xi_L2_m = std::sqrt(xi_sq / s.runs);
    s.xi_dot_L2_m_s = std::sqrt(xi_dot_sq / s.runs);
    s.J_mean /= s.runs;
    laws.push_back(s);
  }
  return laws;
}

void WriteReport(const std::string& dir, const SystemConfig& config,
                 const std::vector<ReportRun>& runs) {
  std::error_code ec;
  std::filesystem::create_directories(dir + "/runs", ec);
  if (ec) throw Error(dir + "/runs: cannot create: " + ec.message());
  std::map<std::string, int> count;
  for (const ReportRun& r : runs)
    WriteRunCsv(dir + "/" + CsvName(r, ++count[RunKey(r.law, r.group)]), r.scored);
  const std::vector<LawSummary> laws = SummariseByLaw(runs);
  WriteSummaryJson(dir + "/summary.json", config, runs, laws);
  WriteMarkdown(dir + "/report.md", laws, runs.size());
  WriteHtml(dir + "/report.html", laws, runs.size());
}

}  // namespace imp::tools
