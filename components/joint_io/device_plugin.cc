#include "joint_io/device_plugin.h"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>

#include "imp/error.h"
#include "joint_io/joint_device.h"

namespace imp {

std::string PluginFile(const std::string& plugin, const std::string& config_dir,
                       const std::string& plugin_dir) {
  if (plugin.find('/') == std::string::npos)
    return plugin_dir + "/libimp_joint_device_" + plugin + ".so";
  if (plugin[0] == '/' || config_dir.empty()) return plugin;
  return config_dir + "/" + plugin;
}

DevicePlugin LoadDevicePlugin(const std::string& path) {
  // RTLD_LOCAL: two plug-ins' symbols never meet; RTLD_NOW: a missing dependency fails here.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw Error("cannot load joint device plug-in: " + std::string(dlerror()));
  DevicePlugin p;
  p.library = std::shared_ptr<void>(handle, [](void* h) { dlclose(h); });
  p.path = path;
  const auto symbol = [&](const char* name) {
    void* s = dlsym(handle, name);
    if (s == nullptr) {
      throw Error(path + ": not a joint device plug-in: no symbol '" + name +
                  "' (see components/joint_io/joint_device_abi.h)");
    }
    return s;
  };
  const auto version =
      reinterpret_cast<ImpJointDeviceAbiVersionFn>(symbol("imp_joint_device_abi_version"));
  const auto api = reinterpret_cast<ImpJointDeviceApiFn>(symbol("imp_joint_device_api"));
  const std::uint32_t v = version();
  if (v != IMP_JOINT_DEVICE_ABI_VERSION) {
    throw Error(path + ": joint device ABI version " + std::to_string(v) +
                ", this joint_io speaks version " + std::to_string(IMP_JOINT_DEVICE_ABI_VERSION) +
                " (rebuild the plug-in against this joint_device_abi.h)");
  }
  p.api = api();
  if (p.api == nullptr) throw Error(path + ": imp_joint_device_api() returned no table");
  const std::string wrong = CheckDeviceApi(*p.api, path);
  if (!wrong.empty()) throw Error(wrong);
  return p;
}

std::string ExecutableDir() {
  char buffer[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buffer, sizeof(buffer) - 1);
  if (n <= 0) return ".";
  const std::string exe(buffer, static_cast<std::size_t>(n));
  return exe.substr(0, exe.find_last_of('/'));
}

}  // namespace imp
