#include "trajectory_generator/process_config.h"

#include "trajectory_generator/trajectory_generator.h"

namespace imp {

JointTrajectory LoadTrajectory(const SystemFile& file) {
  return LoadTrajectory(file.root()["trajectory"]);
}

TrajectoryProcessConfig LoadTrajectoryProcessConfig(const SystemFile& file) {
  return {file.LoadRobot(), LoadTrajectory(file)};
}

}  // namespace imp
