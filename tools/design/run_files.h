#pragma once
// The files one Monte Carlo run of a study gives the distributed system (imp_run --study): the
// study's configuration with the design (law, gains), the duration and the drawn wall position
// written in, and a plant profile with the drawn friction, inertia and sensor seed. Loaded by
// LoadSystemConfig (as the plant and every other process load them) they give exactly
// ConfigFor(study, design, &draw), the configuration imp_design sweep runs in-process.

#include <string>

#include "design/study_runner.h"

namespace imp::tools {

/// Where WriteRunFiles wrote a run's files.
struct RunFiles {
  std::string config;   ///< The system configuration (its plant.profile names `profile`).
  std::string profile;  ///< The drawn plant profile.
};

/// A plant profile file (sim/profiles/ format) holding every value of `p`; numbers with 17
/// significant digits, so that they read back bit for bit.
std::string PlantProfileYaml(const PlantProfile& p);

/// Writes DIR/config.yaml and DIR/<profile>_run<RUN>.yaml (DIR exists) for `design` under
/// `draw`, run number `run`. Throws imp::Error naming the file it cannot write.
RunFiles WriteRunFiles(const Study& study, const Design& design, const Draw& draw, int run,
                       const std::string& dir);

}  // namespace imp::tools
