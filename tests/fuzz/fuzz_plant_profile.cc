// libFuzzer harness: the plant profile loader (sim/plant/profile.h) and the plant built from it.
//
// Invariants: a refused profile throws imp::Error with "file:line:col: "; an accepted one builds
// a Plant without an error, and the simulated arm stays finite over 20 periods of any torque
// within Table 1 (the profile can perturb the arm, never break the simulation).

#include <cstdint>
#include <string>

#include "experiment/system_config.h"
#include "fuzz_support.h"
#include "imp/error.h"
#include "plant/plant.h"
#include "plant/profile.h"

namespace {

using namespace imp;

const SystemConfig& Shipped() {
  static const SystemConfig c = LoadSystemConfig(IMP_DEFAULT_CONFIG);
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  PlantProfile profile;
  try {
    profile = LoadPlantProfile(ConfigNode::LoadString(text, "profile.yaml"), "fuzz");
  } catch (const Error& e) {
    fuzz::Check(fuzz::IsLocatedConfigError(e.what()),
                std::string("error without file:line:col: ") + e.what());
    return 0;
  }
  const SystemConfig& c = Shipped();
  const PlantConfig pc =
      MakePlantConfig(c.nominal, c.plant.wall, profile, c.joint_io.tau_limit_Nm, c.plant.substeps);
  try {
    Plant plant(pc, Vec2(0.1, -0.1), Vec2::Zero());
    for (int k = 0; k < 20; ++k) {
      const double s = (k % 2 == 0) ? 1.0 : -1.0;  // full torque, alternating: a hard shake
      plant.Step(s * c.joint_io.tau_limit_Nm, c.h_s);
      fuzz::Check(plant.q().allFinite() && plant.qd().allFinite(), "plant state not finite");
      fuzz::Check(plant.ReadForceTorque().allFinite(), "F/T reading not finite");
    }
  } catch (const Error& e) {
    fuzz::Check(false, std::string("accepted profile breaks the plant: ") + e.what());
  }
  return 0;
}
