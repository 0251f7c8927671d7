#include "experiment/run_report.h"

#include <cerrno>
#include <cmath>
#include <cstring>

#include "imp/error.h"

namespace imp {

PaperValues PaperResult(const std::string& law) {
  if (law == "pd") return {0.0054, 0.0083};
  if (law == "tanhd") return {0.0047, 0.0062};
  if (law == "hogan") return {0.0664, 0.0328};
  return {std::nan(""), std::nan("")};  // not in the paper (JSON null)
}

void PrintTable(std::FILE* out, const std::vector<RunSummary>& runs) {
  std::fprintf(out, "%-6s %-8s %12s %8s %14s %8s %10s %11s %11s %18s\n", "law", "profile",
               "|xi|L2 [m]", "paper", "|xi'|L2 [m/s]", "paper", "max|fe| N", "peak|t1| Nm",
               "peak|t2| Nm", "x_final [m]");
  for (const RunSummary& r : runs) {
    const RunMetrics& m = r.metrics;
    const PaperValues p = PaperResult(r.law.name);
    std::fprintf(out, "%-6s %-8s %12.6f %8.4f %14.6f %8.4f %10.3f %11.3f %11.3f (%.4f, %.4f)\n",
                 LawName(r.law), r.profile.c_str(), m.xi_L2_m, p.xi_L2_m, m.xi_dot_L2_m_s,
                 p.xi_dot_L2_m_s, m.f_max_N, m.tau_peak_Nm(0), m.tau_peak_Nm(1), m.x_final_m(0),
                 m.x_final_m(1));
  }
}

Json RunJson(const RunSummary& r) {
  const RunMetrics& m = r.metrics;
  const PaperValues p = PaperResult(r.law.name);
  Json j;
  j["law"] = LawName(r.law);
  j["profile"] = r.profile;
  j["xi_L2_m"] = m.xi_L2_m;
  j["xi_dot_L2_m_s"] = m.xi_dot_L2_m_s;
  j["f_max_N"] = m.f_max_N;
  j["tau_peak_Nm"] = {m.tau_peak_Nm(0), m.tau_peak_Nm(1)};
  j["tau_rms_Nm"] = {m.tau_rms_Nm(0), m.tau_rms_Nm(1)};
  j["x_final_m"] = {m.x_final_m(0), m.x_final_m(1)};
  j["duration_s"] = m.duration_s;
  j["samples"] = m.samples;
  j["paper_xi_L2_m"] = p.xi_L2_m;
  j["paper_xi_dot_L2_m_s"] = p.xi_dot_L2_m_s;
  return j;
}

std::string ToJson(const RunSummary& r) { return DumpJson(RunJson(r)); }

void WriteSeriesCsv(const std::string& path, const std::vector<CycleRecord>& series,
                    const RunMetrics& metrics) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw Error(path + ": cannot write CSV: " + std::strerror(errno));
  std::fprintf(f,
               "t_s,q1_rad,q2_rad,qd1_rad_s,qd2_rad_s,x_m,y_m,x_d_m,y_d_m,x_fe_m,y_fe_m,xi_x_m,"
               "xi_y_m,xi_dot_x_m_s,xi_dot_y_m_s,f_x_N,f_y_N,f_true_x_N,f_true_y_N,x_true_m,"
               "y_true_m,tau_cmd1_Nm,tau_cmd2_Nm,tau1_Nm,tau2_Nm,V,V_dot,J,near_singular\n");
  const double f_max_sq = metrics.f_max_N * metrics.f_max_N;
  for (const CycleRecord& r : series) {
    const double J = InteractionIndex(r.xi_m, r.x_d_m - r.x_fe_m, r.f_e_N, f_max_sq);  // (31)
    std::fprintf(f,
                 "%.6f,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                 "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                 "%.10g,%.10g,%d\n",
                 r.t_s, r.q_rad(0), r.q_rad(1), r.qd_rad_s(0), r.qd_rad_s(1), r.x_m(0), r.x_m(1),
                 r.x_d_m(0), r.x_d_m(1), r.x_fe_m(0), r.x_fe_m(1), r.xi_m(0), r.xi_m(1),
                 r.xi_dot_m_s(0), r.xi_dot_m_s(1), r.f_e_N(0), r.f_e_N(1), r.f_e_true_N(0),
                 r.f_e_true_N(1), r.x_true_m(0), r.x_true_m(1), r.tau_cmd_Nm(0), r.tau_cmd_Nm(1),
                 r.tau_applied_Nm(0), r.tau_applied_Nm(1), r.V, r.V_dot, J,
                 r.near_singular ? 1 : 0);
  }
  if (std::fclose(f) != 0) throw Error(path + ": error while writing CSV");
}

}  // namespace imp
