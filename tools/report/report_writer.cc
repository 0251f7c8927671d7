#include "report/report_writer.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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

// The JointState each sample answered, by sequence number (joint_io's, the first one seen).
std::map<std::uint64_t, const msg::JointState*> JointsBySeq(const ReportRun& run) {
  std::map<std::uint64_t, const msg::JointState*> by_seq;
  for (const msg::JointState& js : run.joints) by_seq.emplace(js.header.seq, &js);
  return by_seq;
}

void WriteRunCsv(const std::string& path, const ReportRun& run) {
  File f = Open(path);
  std::fprintf(f.get(),
               "t_s,x_m,y_m,x_d_m,y_d_m,x_fe_m,y_fe_m,xi_x_m,xi_y_m,xi_dot_x_m_s,xi_dot_y_m_s,"
               "f_x_N,f_y_N,tau1_Nm,tau2_Nm,J,mode,V,V_dot,q1_rad,q2_rad,qd1_rad_s,qd2_rad_s\n");
  const auto joints = JointsBySeq(run);
  for (const ScoredSample& s : run.scored.series) {
    std::fprintf(f.get(),
                 "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
                 "%.9g,%u,%.9g,%.9g",
                 s.t_s, s.x_m(0), s.x_m(1), s.x_d_m(0), s.x_d_m(1), s.x_fe_m(0), s.x_fe_m(1),
                 s.xi_m(0), s.xi_m(1), s.xi_dot_m_s(0), s.xi_dot_m_s(1), s.f_e_N(0), s.f_e_N(1),
                 s.tau_Nm(0), s.tau_Nm(1), s.J, s.mode, s.V, s.V_dot);
    const auto js = joints.find(s.answered_seq);
    if (js == joints.end()) {
      std::fprintf(f.get(), ",nan,nan,nan,nan\n");  // JointState not recorded
    } else {
      const msg::JointState& j = *js->second;
      std::fprintf(f.get(), ",%.9g,%.9g,%.9g,%.9g\n", j.q_rad[0], j.q_rad[1], j.qd_rad_s[0],
                   j.qd_rad_s[1]);
    }
  }
  Close(std::move(f), path);
}

bool WallClock(const ReportRun& run) {
  const auto c = run.provenance.find("clock");
  return c != run.provenance.end() && c->second == "wall";
}

std::string Value(const std::map<std::string, std::string>& m, const std::string& key) {
  const auto v = m.find(key);
  return v == m.end() || v->second.empty() ? "—" : v->second;
}

// Wall runs: the latency samples and the Diagnostics timeline beside the run's series.
void WriteWallCsvs(const std::string& dir, const std::string& base, const ReportRun& run,
                   Json& entry) {
  if (!run.latency_us.empty()) {
    const std::string name = base + "_latency.csv", path = dir + "/" + name;
    File f = Open(path);
    std::fprintf(f.get(), "latency_us\n");
    for (double us : run.latency_us) std::fprintf(f.get(), "%.3f\n", us);
    Close(std::move(f), path);
    entry["latency_csv"] = name;
  }
  if (!run.deadlines.empty()) {
    const std::string name = base + "_deadlines.csv", path = dir + "/" + name;
    File f = Open(path);
    std::fprintf(f.get(), "t_s,component,deadline_missed\n");
    for (const DeadlinePoint& d : run.deadlines) {
      std::fprintf(f.get(), "%.6f,%s,%llu\n", d.t_s, d.component.c_str(),
                   static_cast<unsigned long long>(d.deadline_missed));
    }
    Close(std::move(f), path);
    entry["deadlines_csv"] = name;
  }
}

void WriteSummaryJson(const std::string& dir, const SystemConfig& config,
                      const std::vector<ReportRun>& runs, const std::vector<LawSummary>& laws) {
  const std::string path = dir + "/summary.json";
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
    run["clock"] = Value(r.provenance, "clock");
    run["provenance"] = Json::object();
    for (const auto& [key, value] : r.provenance) run["provenance"][key] = value;
    run["rates_hz"] = Json::object();
    for (const auto& [topic, hz] : r.rates_hz) run["rates_hz"][topic] = hz;
    run["joints_recorded"] = !r.joints.empty();
    if (WallClock(r)) {
      const std::string csv = run["csv"].get<std::string>();
      WriteWallCsvs(dir, csv.substr(0, csv.size() - 4), r, run);
    }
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
  summary["figures"] = Json::array();
  for (const Figure& fig : Figures(runs)) {
    summary["figures"].push_back({{"file", fig.file}, {"caption", fig.caption}});
  }
  File f = Open(path);
  std::fprintf(f.get(), "%s\n", DumpJson(summary, 2).c_str());
  Close(std::move(f), path);
}

// The report as blocks, rendered once as Markdown and once as HTML.
struct Block {
  enum Kind { kHeading, kParagraph, kTable, kFigure } kind;
  std::vector<std::vector<std::string>> rows;  ///< kTable: headings first; else one cell
};

std::string Ratio(double ours, double paper) {
  if (!(paper > 0)) return "—";
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", ours / paper);
  return b;
}

std::string Number(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

std::vector<std::string> ResultRow(const LawSummary& l) {
  const PaperValues p = PaperResult(l.law);
  return {l.key,
          std::to_string(l.runs),
          Number("%.4f", l.xi_L2_m),
          Number("%.4f", p.xi_L2_m),
          Ratio(l.xi_L2_m, p.xi_L2_m),
          Number("%.4f", l.xi_dot_L2_m_s),
          Number("%.4f", p.xi_dot_L2_m_s),
          Ratio(l.xi_dot_L2_m_s, p.xi_dot_L2_m_s),
          Number("%.4g", l.J_mean),
          Number("%.2f", l.f_max_N),
          Number("%.2f", l.tau_peak_Nm(0)) + " / " + Number("%.2f", l.tau_peak_Nm(1))};
}

// One row per recording: how it was made (imp_record's "recording" metadata).
std::vector<std::vector<std::string>> ProvenanceRows(const std::vector<ReportRun>& runs) {
  std::vector<std::vector<std::string>> rows = {{"recording", "law", "date (UTC)", "commit",
                                                 "clock", "vendor per process", "profile",
                                                 "configuration (SHA-256)", "h / rate", "schema"}};
  std::vector<std::string> seen;
  for (const ReportRun& r : runs) {
    if (std::find(seen.begin(), seen.end(), r.source) != seen.end()) continue;
    seen.push_back(r.source);
    const auto& p = r.provenance;
    std::string vendors = Value(p, "vendors");
    vendors += "; recorder=" + Value(p, "vendor");  // "—": not recorded (schema version 1)
    const std::string sha = Value(p, "config_sha256");
    std::string rate = "—";
    if (p.count("h_s") != 0) {
      const double h = std::atof(p.at("h_s").c_str());
      rate = "h = " + p.at("h_s") + " s, " + Number("%g Hz", h > 0 ? 1 / h : 0);
      if (p.count("plant_substeps") != 0) rate += " (plant RK4 ×" + p.at("plant_substeps") + ")";
    }
    rows.push_back({std::filesystem::path(r.source).filename().string(), r.law,
                    Value(p, "date_utc"), Value(p, "commit"), Value(p, "clock"), vendors,
                    Value(p, "profile"), Value(p, "config") + " (" + sha + ")", rate,
                    Value(p, "schema_version")});
  }
  return rows;
}

std::string RatesLine(const ReportRun& r) {
  std::string line = std::filesystem::path(r.source).filename().string() + ", recorded rates:";
  for (const auto& [topic, hz] : r.rates_hz)
    line += " " + topic + " " + Number("%.1f Hz", hz) + ";";
  line.back() = '.';
  return line;
}

std::vector<Block> ReportBlocks(const std::vector<ReportRun>& runs,
                                const std::vector<LawSummary>& laws,
                                const std::string& config_sha256, const SystemConfig& config) {
  std::vector<Block> doc;
  const auto paragraph = [&](const std::string& text) {
    doc.push_back({Block::kParagraph, {{text}}});
  };
  doc.push_back({Block::kHeading, {{"Impedance control report"}}});
  paragraph(std::to_string(runs.size()) +
            " run(s). ‖ξ‖L2 and ‖ξ̇‖L2 (eqs. 29–30) are RMS averages over the runs of each law, "
            "as in §4.3 of the paper; mean J is the time mean of eq. (31) averaged over the "
            "runs.");
  doc.push_back({Block::kHeading, {{"How the runs were made"}}});
  doc.push_back({Block::kTable, ProvenanceRows(runs)});
  std::vector<std::string> seen;
  std::string profile;
  for (const ReportRun& r : runs) {
    if (profile.empty() && r.provenance.count("profile") != 0) profile = r.provenance.at("profile");
    if (std::find(seen.begin(), seen.end(), r.source) != seen.end()) continue;
    seen.push_back(r.source);
    if (!r.rates_hz.empty()) paragraph(RatesLine(r));
    const auto sha = r.provenance.find("config_sha256");
    if (!config_sha256.empty() && sha != r.provenance.end() && sha->second != config_sha256) {
      paragraph("Warning: " + std::filesystem::path(r.source).filename().string() +
                " was recorded with a configuration of SHA-256 " + sha->second +
                ", not the one given to imp_report (" + config.source + ", " + config_sha256 +
                "), from which h, the Table 1 limits and the wall were taken.");
    }
    if (r.provenance.count("date_utc") == 0) {
      paragraph(std::filesystem::path(r.source).filename().string() +
                ": recorded before imp_record kept the provenance (schema version 1); only "
                "the recorder's vendor, clock and configuration path are known.");
    }
  }
  if (profile.empty()) profile = config.profile.name;
  doc.push_back({Block::kHeading, {{"Results"}}});
  std::vector<std::vector<std::string>> table = {
      {"law", "runs", "‖ξ‖L2 [m]", "paper", "ours / paper", "‖ξ̇‖L2 [m/s]", "paper", "ours / paper",
       "mean J", "max ‖f_e‖ [N]", "peak τ1 / τ2 [N·m]"}};
  double lo = 1e300, hi = 0;
  for (const LawSummary& l : laws) {
    table.push_back(ResultRow(l));
    const PaperValues p = PaperResult(l.law);
    for (double ratio : {l.xi_L2_m / p.xi_L2_m, l.xi_dot_L2_m_s / p.xi_dot_L2_m_s}) {
      if (std::isfinite(ratio) && ratio > 0) {
        lo = std::min(lo, ratio);
        hi = std::max(hi, ratio);
      }
    }
  }
  doc.push_back({Block::kTable, table});
  if (hi > 0) {
    paragraph("Ours over the paper's values range from " + Number("%.2f", lo) + " to " +
              Number("%.2f", hi) + ". " + DeviationNote(profile));
  }
  doc.push_back({Block::kHeading, {{"Figures"}}});
  for (const Figure& fig : Figures(runs))
    doc.push_back({Block::kFigure, {{fig.file, fig.caption}}});
  return doc;
}

std::string MarkdownCell(std::string text) {
  for (char& c : text) c = c == '|' || c == '\n' ? ' ' : c;
  return text;
}

std::string HtmlText(const std::string& text) {
  std::string out;
  for (char c : text) {
    out += c == '&'   ? "&amp;"
           : c == '<' ? "&lt;"
           : c == '>' ? "&gt;"
           : c == '"' ? "&quot;"
                      : std::string(1, c);
  }
  return out;
}

void WriteMarkdown(const std::string& path, const std::vector<Block>& doc) {
  File f = Open(path);
  std::FILE* o = f.get();
  bool title = true;
  for (const Block& b : doc) {
    switch (b.kind) {
      case Block::kHeading:
        std::fprintf(o, "%s %s\n\n", title ? "#" : "##", b.rows[0][0].c_str());
        title = false;
        break;
      case Block::kParagraph:
        std::fprintf(o, "%s\n\n", b.rows[0][0].c_str());
        break;
      case Block::kTable:
        for (std::size_t i = 0; i < b.rows.size(); ++i) {
          std::fprintf(o, "|");
          for (const std::string& c : b.rows[i]) std::fprintf(o, " %s |", MarkdownCell(c).c_str());
          std::fprintf(o, "\n");
          if (i == 0) {
            std::fprintf(o, "|");
            for (std::size_t k = 0; k < b.rows[0].size(); ++k) std::fprintf(o, "---|");
            std::fprintf(o, "\n");
          }
        }
        std::fprintf(o, "\n");
        break;
      case Block::kFigure:
        std::fprintf(o, "![%s](%s)\n\n", b.rows[0][1].c_str(), b.rows[0][0].c_str());
        break;
    }
  }
  Close(std::move(f), path);
}

void WriteHtml(const std::string& path, const std::vector<Block>& doc) {
  File f = Open(path);
  std::FILE* o = f.get();
  std::fprintf(o,
               "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Impedance control "
               "report</title>\n<style>body{font-family:sans-serif;max-width:70em;margin:auto}"
               "table{border-collapse:collapse}td,th{border:1px solid #999;padding:.2em .6em;"
               "text-align:right}img{max-width:100%%}</style></head><body>\n");
  bool title = true;
  for (const Block& b : doc) {
    switch (b.kind) {
      case Block::kHeading:
        std::fprintf(o, "<%s>%s</%s>\n", title ? "h1" : "h2", HtmlText(b.rows[0][0]).c_str(),
                     title ? "h1" : "h2");
        title = false;
        break;
      case Block::kParagraph:
        std::fprintf(o, "<p>%s</p>\n", HtmlText(b.rows[0][0]).c_str());
        break;
      case Block::kTable:
        std::fprintf(o, "<table>\n");
        for (std::size_t i = 0; i < b.rows.size(); ++i) {
          std::fprintf(o, "<tr>");
          for (const std::string& c : b.rows[i]) {
            std::fprintf(o, "<%s>%s</%s>", i == 0 ? "th" : "td", HtmlText(c).c_str(),
                         i == 0 ? "th" : "td");
          }
          std::fprintf(o, "</tr>\n");
        }
        std::fprintf(o, "</table>\n");
        break;
      case Block::kFigure:
        std::fprintf(o, "<figure><img src=\"%s\" alt=\"%s\"><figcaption>%s</figcaption></figure>\n",
                     HtmlText(b.rows[0][0]).c_str(), HtmlText(b.rows[0][1]).c_str(),
                     HtmlText(b.rows[0][1]).c_str());
        break;
    }
  }
  std::fprintf(o, "</body></html>\n");
  Close(std::move(f), path);
}

}  // namespace

std::vector<Figure> Figures(const std::vector<ReportRun>& runs) {
  std::vector<Figure> figures = {
      {"fig2_xy.png", "Fig. 2: trajectory on the x–y plane"},
      {"fig3_impedance_error.png", "Fig. 3: impedance error and its derivative"},
      {"fig4_forces.png", "Fig. 4: interaction forces"},
      {"fig5_torques.png", "Fig. 5: applied joint torques"},
      {"fig6_index.png", "Fig. 6: interaction performance index J (31)"},
      {"fig2_contact_zoom.png", "Fig. 2, contact region: the path along the wall"},
      {"fig_per_law.png", "ξ, f_e and τ of each law on its own scale"},
      {"fig_lyapunov.png", "Lyapunov function V(t) (17) and its derivative V̇(t) (20)"},
      {"fig_joints.png", "Joint space: q(t) and q̇(t) from JointState"}};
  bool latency = false, deadlines = false;
  for (const ReportRun& r : runs) {
    latency = latency || (WallClock(r) && !r.latency_us.empty());
    deadlines = deadlines || (WallClock(r) && !r.deadlines.empty());
  }
  if (latency) {
    figures.push_back(
        {"fig_latency_cdf.png", "JointState → JointCommand latency, CDF (wall clock)"});
  }
  if (deadlines) {
    figures.push_back(
        {"fig_deadline_misses.png", "Deadline misses over the run, from Diagnostics"});
  }
  return figures;
}

std::string DeviationNote(const std::string& profile) {
  if (profile == "ideal") {
    return "Profile ideal: the plant is the controller's own nominal model with perfect sensors, "
           "so the errors are far below the paper's real arm; what remains is the sampled-data "
           "loop (docs/profiles.md).";
  }
  if (profile == "rig") {
    return "Profile rig: the plant's Coulomb friction is 1.2× and its inertias 1.04× what the "
           "controller assumes, with Table 1 encoders and the F/T sensor's noise and offset "
           "(docs/profiles.md). PD's ‖ξ‖L2 is of the paper's size and Hogan's an order of "
           "magnitude worse, as in the paper; Tanh-D equals PD here (tanh ξ ≈ ξ at millimetre "
           "errors) where the paper's five runs on real hardware found it 13 % better, and the "
           "deterministic plant has none of the rig's run-to-run variation.";
  }
  return "Profile " + profile +
         ": see its file and docs/profiles.md for how it differs from "
         "the paper's arm.";
}

std::string RunKey(const std::string& law, const std::string& group) {
  return group.empty() ? law : law + "@" + group;
}

std::vector<LawSummary> SummariseByLaw(const std::vector<ReportRun>& runs) {
  std::vector<std::string> laws_seen;
  for (const LawEntry& e : RegisteredLaws()) laws_seen.push_back(e.name);
  for (const ReportRun& r : runs) {
    if (std::find(laws_seen.begin(), laws_seen.end(), r.law) == laws_seen.end()) {
      laws_seen.push_back(r.law);
    }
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
                 const std::vector<ReportRun>& runs, const std::string& config_sha256) {
  std::error_code ec;
  std::filesystem::create_directories(dir + "/runs", ec);
  if (ec) throw Error(dir + "/runs: cannot create: " + ec.message());
  std::map<std::string, int> count;
  for (const ReportRun& r : runs) {
    WriteRunCsv(dir + "/" + CsvName(r, ++count[RunKey(r.law, r.group)]), r);
  }
  const std::vector<LawSummary> laws = SummariseByLaw(runs);
  WriteSummaryJson(dir, config, runs, laws);
  const std::vector<Block> doc = ReportBlocks(runs, laws, config_sha256, config);
  WriteMarkdown(dir + "/report.md", doc);
  WriteHtml(dir + "/report.html", doc);
}

}  // namespace imp::tools
