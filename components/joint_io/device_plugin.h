#pragma once
// Loading a joint device plug-in (joint_device_abi.h) with dlopen: the library, its two symbols,
// its ABI version and its table checked before anything is created from it.

#include <memory>
#include <string>

#include "joint_io/joint_device_abi.h"

namespace imp {

/// A loaded plug-in: its table stays valid while `library` lives.
struct DevicePlugin {
  std::shared_ptr<void> library;  ///< dlopen handle, dlclose'd by the last owner.
  const ImpJointDeviceApi* api = nullptr;
  std::string path;  ///< Where it was loaded from.
};

/// The file a plug-in `plugin` names: a path (anything with a '/'; relative to `config_dir`),
/// or a bare NAME → `libimp_joint_device_NAME.so` in `plugin_dir` (joint_io's own folder).
std::string PluginFile(const std::string& plugin, const std::string& config_dir,
                       const std::string& plugin_dir);

/// dlopens `path` and checks it: both symbols present, imp_joint_device_abi_version() and the
/// table's version equal to IMP_JOINT_DEVICE_ABI_VERSION, every function present. Throws
/// imp::Error naming the file and what is wrong.
DevicePlugin LoadDevicePlugin(const std::string& path);

/// The folder of the running executable (/proc/self/exe), where built plug-ins are found.
std::string ExecutableDir();

}  // namespace imp
