#pragma once
// What imp_trajectory_generator loads from the system file: `robot:` (the nominal kinematics of
// eqs. 27–28) and `trajectory:`, besides `timing:`. Nothing of the other sections.

#include "imp/arm_model.h"
#include "imp/system_file.h"
#include "imp/trajectory.h"

namespace imp {

/// `trajectory:` (required).
JointTrajectory LoadTrajectory(const SystemFile& file);

struct TrajectoryProcessConfig {
  TwoLinkParameters nominal;  ///< `robot:`
  JointTrajectory trajectory;
};

TrajectoryProcessConfig LoadTrajectoryProcessConfig(const SystemFile& file);

}  // namespace imp
