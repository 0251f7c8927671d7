#pragma once
// Trajectory-generator step: time → CartesianSetpoint (x_d, ẋ_d, ẍ_d) from cubic joint segments
// (eq. 26) through the nominal kinematics (27–28).
//
// Process (components/trajectory_generator): publishes CartesianSetpoint each period h.

#include "imp/arm_model.h"
#include "imp/config_node.h"
#include "imp/trajectory.h"

namespace imp {

/// Reads `trajectory: {segments: [{t0_s, tf_s, q0_deg, qf_deg}, ...]}`.
JointTrajectory LoadTrajectory(const ConfigNode& section);

/// Evaluates the desired task motion at any time; stateless and allocation-free.
class TrajectoryGenerator {
 public:
  TrajectoryGenerator(const TwoLinkParameters& nominal, JointTrajectory trajectory);
  TaskReference Update(double t_s) const;
  const JointTrajectory& trajectory() const { return trajectory_; }

 private:
  TwoLinkParameters model_;
  JointTrajectory trajectory_;
};

}  // namespace imp
