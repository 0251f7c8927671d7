#include "design/system_design_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "imp/arm_model.h"

namespace imp::tools {
namespace {

constexpr int kStates = 40;  // intervals of the trajectory: 41 operating points

// Slope ∂f_r/∂q̇ of the smooth friction f_v q̇ + f_c tanh(q̇/ε) at q̇ (f_c/ε at rest: steep),
// mapped to the task frame per unit mass, J M⁻¹ (∂f_r/∂q̇) J⁻¹ [1/s], with the nominal M and J
// at q (the check's model is exact there).
Mat2 TaskFriction(const TwoLinkParameters& nominal, const TwoLinkParameters& friction,
                  const RunState& s) {
  Vec2 d;
  for (int i = 0; i < 2; ++i) {
    const double c = std::cosh(s.qd_rad_s(i) / friction.coulomb_epsilon_rad_s);
    d(i) = friction.fv_Nms_rad(i) + friction.fc_Nm(i) / friction.coulomb_epsilon_rad_s / (c * c);
  }
  const Mat2 J = Jacobian(nominal, s.q_rad);
  return J * Inertia(nominal, s.q_rad).inverse() * d.asDiagonal() * J.inverse();
}

// ∂f_e/∂ẋ of the wall (6) in contact: b_e along the normal, μ f_n sech²(v_t/v_s)/v_s along the
// tangent (the contact force f_n of the state).
Mat2 WallDamping(const Wall& wall, const TwoLinkParameters& nominal, const RunState& s) {
  const Vec2 x = ForwardKinematics(nominal, s.q_rad);
  const Vec2 v = Jacobian(nominal, s.q_rad) * s.qd_rad_s;
  const Vec2 tangent{-wall.normal(1), wall.normal(0)};
  const double f_n = std::max(
      0.0, wall.k_e_N_m * wall.normal.dot(x - wall.point_m) + wall.b_e_Ns_m * wall.normal.dot(v));
  const double c = std::cosh(tangent.dot(v) / wall.slip_velocity_m_s);
  return wall.b_e_Ns_m * wall.normal * wall.normal.transpose() +
         wall.mu * f_n / wall.slip_velocity_m_s / (c * c) * tangent * tangent.transpose();
}

}  // namespace

ConfigurationRunRecorder::ConfigurationRunRecorder(const SystemConfig& config) : h_s_(config.h_s) {
  const double t_end = std::min(config.trajectory.end_time_s(), config.duration_s - config.h_s);
  for (int j = 0; j <= kStates; ++j) sample_at_.push_back(std::lround(t_end * j / kStates / h_s_));
}

void ConfigurationRunRecorder::Add(const CycleRecord& r) {
  if (r.tau_cmd_Nm.allFinite())
    run_.tau_cmd_peak_Nm = run_.tau_cmd_peak_Nm.cwiseMax(r.tau_cmd_Nm.cwiseAbs());
  const long k = std::lround(r.t_s / h_s_);
  if (std::find(sample_at_.begin(), sample_at_.end(), k) == sample_at_.end()) return;
  run_.states.push_back({r.t_s, r.q_rad, r.qd_rad_s, r.f_e_true_N.squaredNorm() > 0});
}

ConfigurationRun RunConfiguration(const SystemConfig& config) {
  ConfigurationRunRecorder recorder(config);
  RunExperiment(config, config.controller.law, [&](const CycleRecord& r) { recorder.Add(r); });
  return recorder.run();
}

DesignCheckSetup SystemDesignSetup(const SystemConfig& c, const ConfigurationRun& run) {
  DesignCheckSetup s = ControllerDesignSetup(c.controller, c.nominal);
  const Wall& wall = c.plant.wall;
  s.loop.contact_stiffness_N_m = wall.k_e_N_m * wall.normal * wall.normal.transpose();
  s.loop.velocity_differenced = !c.plant.encoder.reports_velocity;
  s.loop.velocity_cutoff_hz = c.joint_io.velocity_cutoff_hz;
  // Linearised where the arm is (at the wall, not at the desired point beyond it), with the
  // friction's slope at its velocity: at rest f_c/ε dominates the loop in contact.
  for (const RunState& state : run.states) {
    if (!state.q_rad.allFinite() || !state.qd_rad_s.allFinite()) continue;  // a diverged run
    const Mat2 J = Jacobian(c.nominal, state.q_rad);
    ContactPose p;
    p.t_s = state.t_s;
    p.in_contact = state.in_contact;
    p.task_mobility_1_kg = J * Inertia(c.nominal, state.q_rad).inverse() * J.transpose();
    p.friction_plant_1_s = TaskFriction(c.nominal, c.plant.arm, state);
    p.friction_compensation_1_s = TaskFriction(c.nominal, c.nominal, state);
    if (state.in_contact) p.contact_damping_Ns_m = WallDamping(wall, c.nominal, state);
    s.contact_poses.push_back(p);
  }
  return s;
}

CheckRow PeakTorqueRow(const SystemConfig& c, const ConfigurationRun& run) {
  const Vec2& peak = run.tau_cmd_peak_Nm;
  const Vec2 ratio = peak.cwiseQuotient(c.joint_io.tau_limit_Nm);
  char note[160];
  std::snprintf(note, sizeof note, "tau1 %.2f of %.0f N·m, tau2 %.2f of %.0f N·m (profile %s)",
                peak(0), c.joint_io.tau_limit_Nm(0), peak(1), c.joint_io.tau_limit_Nm(1),
                c.profile.name.c_str());
  const double worst = ratio.maxCoeff();
  return {"peak_torque", "peak |tau_i| on the paper's trajectory / Table 1 limit < 1",
          worst,         1.0,
          1.0 - worst,   worst < 1.0,
          note};
}

std::vector<CheckRow> CheckSystemDesign(const SystemConfig& c, const ConfigurationRun& run) {
  std::vector<CheckRow> rows = CheckDesign(SystemDesignSetup(c, run));
  rows.push_back(PeakTorqueRow(c, run));
  return rows;
}

std::vector<CheckRow> CheckSystemDesign(const SystemConfig& c) {
  return CheckSystemDesign(c, RunConfiguration(c));
}

}  // namespace imp::tools
