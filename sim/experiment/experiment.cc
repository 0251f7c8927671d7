#include "experiment/experiment.h"

#include <cmath>

#include "trajectory_generator/trajectory_generator.h"

namespace imp {

RunMetrics RunExperiment(const SystemConfig& config, const Law& law,
                         const std::function<void(const CycleRecord&)>& on_cycle) {
  ControllerConfig controller_config = config.controller;
  controller_config.law = law;
  const JointReference start = config.trajectory.Evaluate(0.0);

  // One step function per future process; the loop body is what the transport will carry.
  Plant plant(config.plant, start.q_rad + config.initial_offset_rad, start.qd_rad_s);
  ForceSensorProcessor force_sensor(config.force_sensor);
  JointIo joint_io(config.joint_io);
  TrajectoryGenerator trajectory(config.nominal, config.trajectory);
  ImpedanceController controller(config.nominal, controller_config);
  MetricsAccumulator metrics(config.h_s);

  const long steps = std::lround(config.duration_s / config.h_s);
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * config.h_s;
    const WrenchSample wrench = force_sensor.Update(plant.ReadForceTorque());
    const JointSample joint = joint_io.Read(t, plant.ReadJoints());
    const TaskReference setpoint = trajectory.Update(t);
    const ControllerOutput out = controller.Update({joint, wrench.planar_force_N(), setpoint});
    const Vec2 tau = joint_io.Write(out.tau_Nm);
    metrics.Add({out.error.xi, out.error.xi_dot, out.x_m, out.f_e_N, tau});
    if (on_cycle) {
      CycleRecord r;
      r.t_s = t;
      r.q_rad = joint.q_rad;
      r.qd_rad_s = joint.qd_rad_s;
      r.x_m = out.x_m;
      r.x_d_m = out.x_d_m;
      r.x_fe_m = out.x_fe_m;
      r.xi_m = out.error.xi;
      r.xi_dot_m_s = out.error.xi_dot;
      r.f_e_N = out.f_e_N;
      r.f_e_true_N = plant.ContactForceNow();
      r.x_true_m = plant.x();
      r.tau_cmd_Nm = out.tau_Nm;
      r.tau_applied_Nm = tau;
      r.V = out.V;
      r.V_dot = out.V_dot;
      r.near_singular = out.near_singular;
      on_cycle(r);
    }
    plant.Step(tau, config.h_s);
  }
  return metrics.Result();
}

}  // namespace imp
