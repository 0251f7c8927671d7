#pragma once
// Where a binary finds the project's data (configuration, QoS, profiles, deployments, the plot
// script): beside itself, so an installed prefix and a build tree work alike and nothing depends
// on the machine the binary was built on.
//
// The data folder mirrors the source tree's data folders (deploy/config, deploy/deployments,
// sim/profiles, tools/report, idl): `<prefix>/share/impedance_dds/...` when installed, and
// `build/share/impedance_dds/...` (symbolic links into the sources) in a build tree.

#include <string>

namespace imp::cli {

/// The directory of the running executable (from /proc/self/exe). Throws std::runtime_error when
/// the kernel does not say.
std::string ProgramDirectory();

/// $IMP_DATA_DIR when set and not empty, else ProgramDirectory()/../share/impedance_dds.
std::string DataDirectory();

/// DataDirectory() + "/" + relative, e.g. DataPath("deploy/config/qos.yaml").
std::string DataPath(const std::string& relative);

/// The system configuration every binary reads unless given --config.
std::string DefaultConfigPath();

/// The folder of the plant profiles (`<name>.yaml`).
std::string DefaultProfilesDirectory();

}  // namespace imp::cli
