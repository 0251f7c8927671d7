#pragma once
// The whole system's configuration: one YAML file with a section per component (DESIGN §1),
// used alike by the in-process reproduction and by every process.

#include <string>

#include "force_sensor/force_sensor.h"
#include "imp/arm_model.h"
#include "impedance_controller/impedance_controller.h"
#include "joint_io/joint_io.h"
#include "plant/profile.h"
#include "trajectory_generator/trajectory_generator.h"

namespace imp {

struct SystemConfig {
  std::string source;         ///< The file it was read from.
  TwoLinkParameters nominal;  ///< `robot:` — what controller and trajectory generator assume.
  double h_s = 0.0025;        ///< `timing.h_s`
  double duration_s = 10.0;   ///< `timing.duration_s`, T_e of (29–30).
  JointTrajectory trajectory{{CubicSegment{}}};
  ControllerConfig controller;
  JointIoConfig joint_io;
  ForceSensorConfig force_sensor;
  PlantProfile profile;
  PlantConfig plant;                       ///< True hardware built from nominal + profile.
  Vec2 initial_offset_rad = Vec2::Zero();  ///< `plant.initial_offset_deg`: start off the path.
};

/// Loads and validates every section; any error is an imp::Error "file:line:col: key: reason".
/// `profile_override` (if non-empty) replaces `plant.profile`, `law_override` (--law) replaces
/// `controller.law` and is checked against the gains like it (eq. 33). A profile name is looked
/// up as `<profiles_dir>/<name>.yaml`; a value with a '/' or ending in .yaml is a path relative
/// to the configuration file.
SystemConfig LoadSystemConfig(const std::string& path, const std::string& profile_override = "",
                              const std::string& law_override = "",
                              const std::string& profiles_dir = IMP_DEFAULT_PROFILES_DIR);

}  // namespace imp
