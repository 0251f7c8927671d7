#pragma once
// What imp_joint_io loads from the system file: `robot:` (the safety monitor's gravity model)
// and `joint_io:` (absent: the defaults), besides `timing:`. Nothing of the other sections.
// `joint_io.device` picks the device: `{kind: plant}` (the default: the simulated plant) or
// `{plugin: PATH_OR_NAME, params: {KEY: VALUE, ...}}` (a driver, joint_device_abi.h).

#include <memory>
#include <optional>
#include <string>

#include "imp/arm_model.h"
#include "imp/system_file.h"
#include "joint_io/joint_device.h"
#include "joint_io/joint_io.h"

namespace imp {

/// `joint_io:` with h_s from `timing.h_s`.
JointIoConfig LoadJointIoConfig(const SystemFile& file);

/// `joint_io.device`, checked in shape; the plug-in itself is opened by OpenPluginDevice.
struct JointDeviceConfig {
  std::string plugin;                ///< "": the simulated plant's device (kind: plant)
  std::string plugin_file;           ///< The shared object `plugin` names (PluginFile).
  std::optional<ConfigNode> node;    ///< `joint_io.device`, for errors with file:line:col.
  std::optional<ConfigNode> params;  ///< `joint_io.device.params` (a mapping of scalars).
};

/// `device` (the node `joint_io.device`); `config_dir`: the system file's folder, against
/// which a relative plug-in path is read; `plugin_dir`: where a plug-in NAME is looked for.
JointDeviceConfig LoadJointDeviceConfig(const ConfigNode& device, const std::string& config_dir,
                                        const std::string& plugin_dir);

struct JointIoProcessConfig {
  TwoLinkParameters nominal;  ///< `robot:`
  JointIoConfig joint_io;     ///< `joint_io:`, h_s = `timing.h_s`
  JointDeviceConfig device;   ///< `joint_io.device`
};

/// `plugin_dir`: where plug-ins named without a path are found (imp_joint_io's own folder).
JointIoProcessConfig LoadJointIoProcessConfig(const SystemFile& file,
                                              const std::string& plugin_dir);

/// `config` with the device `device` chose (imp_joint_io --device): "" keeps it, `plant` the
/// plant device, else a plug-in NAME or path (params stay the configuration's).
JointDeviceConfig OverrideDevice(JointDeviceConfig config, const std::string& device,
                                 const std::string& plugin_dir);

/// Loads the configured plug-in, creates its device with its params and runs its self-check;
/// throws imp::Error at the configuration's place (the param the device names, else `plugin`).
std::shared_ptr<JointDevice> OpenPluginDevice(const JointDeviceConfig& config,
                                              const ImpJointDeviceHost& host);

}  // namespace imp
