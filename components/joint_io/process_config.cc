#include "joint_io/process_config.h"

#include "joint_io/device_plugin.h"

namespace imp {

JointIoConfig LoadJointIoConfig(const SystemFile& file) {
  const double h_s = file.timing().h_s;
  const auto section = file.Section("joint_io");
  JointIoConfig c = section ? LoadJointIoConfig(*section, h_s) : JointIoConfig{};
  c.h_s = h_s;
  return c;
}

JointDeviceConfig LoadJointDeviceConfig(const ConfigNode& n, const std::string& config_dir,
                                        const std::string& plugin_dir) {
  if (!n.IsMap()) n.Fail("expected a mapping: {kind: plant} or {plugin: NAME, params: {...}}");
  n.AllowOnly({"kind", "plugin", "params"});
  JointDeviceConfig c;
  c.node = n;
  if (n.Has("kind") == n.Has("plugin")) n.Fail("give exactly one of 'kind' and 'plugin'");
  if (n.Has("kind")) {
    const std::string kind = n["kind"].AsString();
    if (kind != "plant") {
      n["kind"].Fail("expected plant (a driver is given as plugin: NAME), got '" + kind + "'");
    }
    if (n.Has("params")) n["params"].Fail("the plant device takes no params");
    return c;
  }
  c.plugin = n["plugin"].AsString();
  if (c.plugin.empty()) n["plugin"].Fail("expected a plug-in name or path, got ''");
  c.plugin_file = PluginFile(c.plugin, config_dir, plugin_dir);
  if (n.Has("params")) {
    c.params = n["params"];
    if (!c.params->IsMap()) c.params->Fail("expected a mapping of KEY: VALUE");
  }
  return c;
}

JointIoProcessConfig LoadJointIoProcessConfig(const SystemFile& file,
                                              const std::string& plugin_dir) {
  JointIoProcessConfig c{file.LoadRobot(), LoadJointIoConfig(file), {}};
  const auto section = file.Section("joint_io");
  if (section && section->Has("device")) {
    const std::string& path = file.path();
    const std::size_t slash = path.find_last_of('/');
    const std::string config_dir = slash == std::string::npos ? "." : path.substr(0, slash);
    c.device = LoadJointDeviceConfig((*section)["device"], config_dir, plugin_dir);
  }
  return c;
}

JointDeviceConfig OverrideDevice(JointDeviceConfig c, const std::string& device,
                                 const std::string& plugin_dir) {
  if (device.empty()) return c;
  if (device == "plant") return {};
  c.plugin = device;
  c.plugin_file = PluginFile(device, ".", plugin_dir);
  return c;
}

std::shared_ptr<JointDevice> OpenPluginDevice(const JointDeviceConfig& c,
                                              const ImpJointDeviceHost& host) {
  // At `plugin` in the system file, or at --device when it chose the plug-in.
  const bool in_file =
      c.node && c.node->Has("plugin") && (*c.node)["plugin"].AsString() == c.plugin;
  const auto fail = [&](const std::string& reason) {
    if (in_file) (*c.node)["plugin"].Fail(reason);
    throw Error("--device " + c.plugin + ": " + reason);
  };
  DevicePlugin plugin;
  try {
    plugin = LoadDevicePlugin(c.plugin_file);
  } catch (const Error& e) {
    fail(e.what());
  }
  // The params it declares, in its order; any other key is refused here.
  DeviceParams params;
  std::string accepted;
  for (const char* const* name = plugin.api->param_names; *name != nullptr; ++name) {
    accepted += (accepted.empty() ? "" : ", ") + std::string(*name);
    if (c.params && c.params->Has(*name)) params.emplace_back(*name, (*c.params)[*name].AsString());
  }
  if (c.params && params.size() != c.params->size()) {
    c.params->Fail("a key that " + std::string(plugin.api->name) +
                   " does not take (it takes: " + (accepted.empty() ? "none" : accepted) + ")");
  }
  try {
    auto device = std::make_shared<JointDevice>(*plugin.api, host, params, plugin.library);
    device->SelfCheck();
    return device;
  } catch (const DeviceRefused& e) {
    if (!e.key().empty() && c.params) (*c.params)[e.key()].Fail(e.what());
    fail(plugin.path + ": " + e.what());
  }
  return nullptr;  // not reached: fail throws
}

}  // namespace imp
