#include "run/system_launch.h"

#include <unistd.h>

#include "imp/error.h"

namespace imp::tools {

std::vector<ChildSpec> SystemProcesses(const RunOptions& o, const Law& law,
                                       const std::string& bin_dir) {
  std::vector<ChildSpec> specs;
  for (const std::string& name : SystemComponents()) {
    std::vector<std::string> argv = {bin_dir + "/imp_" + name,
                                     "--config",
                                     o.config,
                                     "--qos",
                                     o.qos,
                                     "--clock",
                                     o.clock,
                                     "--vendor",
                                     o.VendorOf(name),
                                     "--domain",
                                     std::to_string(o.domain),
                                     "--law",
                                     LawName(law)};
    if (!o.profile.empty()) argv.insert(argv.end(), {"--profile", o.profile});
    const auto launch = o.plan.find(name);
    if (launch != o.plan.end()) argv = ExpandLaunch(launch->second, argv);
    specs.push_back({name, argv, o.logs + "/" + LawName(law) + "_" + name + ".log"});
  }
  return specs;
}

std::vector<std::string> StopOrder() {
  return {"joint_io", "impedance_controller", "trajectory_generator", "force_sensor", "plant"};
}

std::vector<std::string> RecorderOptions(const RunOptions& o) {
  std::vector<std::string> common = {
      "--config", o.config,   "--qos",          o.qos,      "--clock",
      o.clock,    "--vendor", o.default_vendor, "--domain", std::to_string(o.domain)};
  if (!o.interface_address.empty())
    common.insert(common.end(), {"--interface", o.interface_address});
  for (const std::string& peer : o.peers) common.insert(common.end(), {"--peer", peer});
  for (const std::string& server : o.discovery_servers) {
    common.insert(common.end(), {"--discovery-server", server});
  }
  // With a discovery server, the processes of another vendor publish through imp_bridge.
  int bridged = 0;
  for (const auto& [name, vendor] : o.vendors) {
    bridged += !o.discovery_servers.empty() && vendor != o.default_vendor ? 1 : 0;
  }
  if (bridged > 0) common.insert(common.end(), {"--bridged", std::to_string(bridged)});
  return common;
}

std::string RecordingFile(const RunOptions& o, const Law& law) {
  std::string file = o.record;
  if (o.all_laws) {
    const size_t dot = file.find_last_of('.');
    const size_t cut =
        dot == std::string::npos || dot < file.find_last_of('/') + 1 ? file.size() : dot;
    file = file.substr(0, cut) + "_" + LawName(law) + file.substr(cut);
  }
  return file;
}

std::string SelfDirectory() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) throw Error("cannot locate imp_run's own directory");
  buf[n] = '\0';
  const std::string self(buf);
  const auto s = self.find_last_of('/');
  return s == std::string::npos ? "." : self.substr(0, s);
}

}  // namespace imp::tools
