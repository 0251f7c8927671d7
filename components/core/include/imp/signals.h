#pragma once
// The signal types several processes exchange (as the payloads of their messages), so that a
// process's step, the controller and the wire conversions share them without including each
// other: joint readings and states, and the processed wrench. Task references are in
// imp/trajectory.h.

#include <optional>

#include "imp/types.h"

namespace imp {

/// What a joint device (real encoders and amplifiers, or the simulated plant) reports.
struct JointReading {
  Vec2 q_rad = Vec2::Zero();
  std::optional<Vec2> qd_rad_s;  ///< Only devices with a velocity sensor (or the ideal plant).
};

/// The joint state of one period: the JointState payload.
struct JointSample {
  double t_s = 0.0;
  Vec2 q_rad = Vec2::Zero();
  Vec2 qd_rad_s = Vec2::Zero();
};

/// One processed F/T reading, in the sensor frame (the paper's convention: force of tool on
/// world): the Wrench payload.
struct WrenchSample {
  Vec6 wrench = Vec6::Zero();
  bool in_range = true;     ///< False if any raw channel exceeded the sensor's range.
  bool bias_ready = false;  ///< False while the start-up bias is still being averaged.
  Vec2 planar_force_N() const { return wrench.head<2>(); }
};

}  // namespace imp
