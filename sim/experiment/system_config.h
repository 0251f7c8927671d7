#pragma once
// The whole system's configuration, composed of every component's own section (DESIGN §1): what
// the in-process reproduction, the plant and imp_run load — the only ones that need it all, and
// the only ones that load a plant profile. Every other process loads its own section with the
// loader in its folder (components/<process>/process_config.h).

#include <string>

#include "force_sensor/force_sensor.h"
#include "imp/arm_model.h"
#include "imp/cli/data_dir.h"
#include "imp/system_file.h"
#include "imp/trajectory.h"
#include "impedance_controller/impedance_controller.h"
#include "joint_io/joint_io.h"
#include "plant/profile.h"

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

/// Loads and validates every section with its owner's loader; any error is an imp::Error
/// "file:line:col: key: reason". `profile_override` (if non-empty) replaces `plant.profile`,
/// `law_override` (--law) replaces `controller.law` and is checked against the gains like it (eq.
/// 33). A profile name is looked up as `<profiles_dir>/<name>.yaml`; a value with a '/' or ending
/// in .yaml is a path relative to the configuration file.
SystemConfig LoadSystemConfig(const std::string& path, const std::string& profile_override = "",
                              const std::string& law_override = "",
                              const std::string& profiles_dir = cli::DefaultProfilesDirectory());
/// The same from a loaded file (the plant's process shell has loaded it already).
SystemConfig LoadSystemConfig(const SystemFile& file, const std::string& profile_override = "",
                              const std::string& law_override = "",
                              const std::string& profiles_dir = cli::DefaultProfilesDirectory());

}  // namespace imp
