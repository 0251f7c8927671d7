#pragma once
// Named disturbance profiles: how the simulated hardware differs from the controller's nominal
// model and from perfect sensors. Each profile is a YAML file in sim/profiles/ (see
// docs/profiles.md for the physical argument behind every value).

#include <string>

#include "imp/config_node.h"
#include "plant/plant.h"

namespace imp {

struct PlantProfile {
  std::string name;
  double payload_kg = 0.0;       ///< Unmodelled mass at the tool tip (sensor + tool).
  Vec2 inertia_scale{1.0, 1.0};  ///< True I1, I2 over nominal.
  Vec2 coulomb_scale{1.0, 1.0};  ///< True Coulomb friction over nominal.
  Vec2 viscous_scale{1.0, 1.0};  ///< True viscous friction over nominal.
  /// Velocity scale of the true Coulomb friction's sign [rad/s]; 0 keeps the nominal one.
  double coulomb_epsilon_rad_s = 0.0;
  EncoderModel encoder;
  FtSensorModel ft;
  double wall_mu = 0.0;
  double wall_damping_Ns_m = 0.0;
};

/// Reads a profile file; errors name the file, line and key.
PlantProfile LoadPlantProfile(const ConfigNode& root, const std::string& name);

/// The true plant: nominal arm perturbed by the profile, the wall and the amplifier limits.
PlantConfig MakePlantConfig(const TwoLinkParameters& nominal, const Wall& wall_geometry,
                            const PlantProfile& profile, const Vec2& tau_limit_Nm, int substeps);

}  // namespace imp
