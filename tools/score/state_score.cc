#include "score/state_score.h"

#include <algorithm>

#include "joint_io/joint_io.h"
#include "wire/convert.h"

namespace imp::tools {

ScoredRun ScoreControllerStates(const SystemConfig& config,
                                std::vector<msg::ControllerState> states, bool keep_series) {
  std::stable_sort(states.begin(), states.end(),
                   [](const auto& a, const auto& b) { return a.answered_seq < b.answered_seq; });
  ScoredRun run;
  JointIo saturation(config.joint_io);
  MetricsAccumulator metrics(config.h_s);
  if (keep_series) run.series.reserve(states.size());
  for (const msg::ControllerState& s : states) {
    ScoredSample p;
    p.t_s = s.t_s;
    p.x_m = wire::ToVec2(s.x_m);
    p.x_d_m = wire::ToVec2(s.x_d_m);
    p.x_fe_m = wire::ToVec2(s.x_fe_m);
    p.xi_m = wire::ToVec2(s.xi_m);
    p.xi_dot_m_s = wire::ToVec2(s.xi_dot_m_s);
    p.f_e_N = wire::ToVec2(s.f_e_N);
    p.tau_Nm = saturation.Write(wire::ToVec2(s.tau_Nm));
    p.mode = static_cast<unsigned>(s.mode);
    p.V = s.V;
    p.V_dot = s.V_dot;
    p.answered_seq = s.answered_seq;
    metrics.Add({p.xi_m, p.xi_dot_m_s, p.x_m, p.f_e_N, p.tau_Nm});
    if (keep_series) run.series.push_back(p);
  }
  run.metrics = metrics.Result();
  const double f_max_sq = run.metrics.f_max_N * run.metrics.f_max_N;
  for (ScoredSample& p : run.series) {
    p.J = InteractionIndex(p.xi_m, p.x_d_m - p.x_fe_m, p.f_e_N, f_max_sq);  // (31)
  }
  return run;
}

}  // namespace imp::tools
