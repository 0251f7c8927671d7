#include "design/system_design_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "experiment/experiment.h"
#include "imp/arm_model.h"

namespace imp::tools {

DesignCheckSetup SystemDesignSetup(const SystemConfig& c) {
  DesignCheckSetup s = ControllerDesignSetup(c.controller, c.nominal);
  const Wall& wall = c.plant.wall;
  s.loop.contact_stiffness_N_m = wall.k_e_N_m * wall.normal * wall.normal.transpose();
  // The poses where the desired point is beyond the wall (the arm rests against it there), at
  // 40 instants of the trajectory and its end (where the arm stays after t_f).
  constexpr int kPoses = 40;
  const double t_end = c.trajectory.end_time_s();
  for (int j = 0; j <= kPoses; ++j) {
    const double t = t_end * j / kPoses;
    const Vec2 q = c.trajectory.Evaluate(t).q_rad;
    if (wall.normal.dot(ForwardKinematics(c.nominal, q) - wall.point_m) <= 0) continue;
    const Mat2 J = Jacobian(c.nominal, q);
    s.contact_poses.push_back({t, J * Inertia(c.nominal, q).inverse() * J.transpose()});
  }
  s.loop.velocity_differenced = !c.plant.encoder.reports_velocity;
  s.loop.velocity_cutoff_hz = c.joint_io.velocity_cutoff_hz;
  return s;
}

CheckRow PeakTorqueRow(const SystemConfig& c) {
  Vec2 peak = Vec2::Zero();
  RunExperiment(c, c.controller.law, [&](const CycleRecord& r) {
    if (r.tau_cmd_Nm.allFinite()) peak = peak.cwiseMax(r.tau_cmd_Nm.cwiseAbs());
  });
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

std::vector<CheckRow> CheckSystemDesign(const SystemConfig& c) {
  std::vector<CheckRow> rows = CheckDesign(SystemDesignSetup(c));
  rows.push_back(PeakTorqueRow(c));
  return rows;
}

}  // namespace imp::tools
