#include "run/system_launch.h"

#include "imp/contract/topics.h"
#include "imp/error.h"
#include "run/miss_report.h"

namespace imp::tools {

namespace {

// The options every process of the run shares: binary, configuration, QoS, clock, vendor, domain.
std::vector<std::string> Common(const RunOptions& o, const std::string& bin_dir,
                                const std::string& name, const std::string& vendor) {
  std::vector<std::string> argv = {bin_dir + "/imp_" + name,
                                   "--config",
                                   o.config,
                                   "--qos",
                                   o.qos,
                                   "--clock",
                                   o.clock,
                                   "--vendor",
                                   vendor,
                                   "--domain",
                                   std::to_string(o.domain)};
  if (!o.security.empty()) argv.insert(argv.end(), {"--security", SecurityFolder(o, name)});
  return argv;
}

// Process `name` with its own command line `argv`, through the launch plan's wrapper if any.
ChildSpec Launched(const RunOptions& o, const Law& law, const std::string& name,
                   std::vector<std::string> argv) {
  const auto launch = o.plan.find(name);
  if (launch != o.plan.end()) argv = ExpandLaunch(launch->second, argv);
  return {name, argv, LogPrefix(o, law) + name + ".log"};
}

}  // namespace

std::vector<ChildSpec> SystemProcesses(const RunOptions& o, const Law& law,
                                       const std::string& bin_dir) {
  std::vector<ChildSpec> specs;
  for (const std::string& name : SystemComponents()) {
    std::vector<std::string> argv = Common(o, bin_dir, name, o.VendorOf(name));
    argv.insert(argv.end(), {"--law", LawName(law)});
    if (!o.profile.empty()) argv.insert(argv.end(), {"--profile", o.profile});
    if (name == "force_sensor" && !o.device.empty())
      argv.insert(argv.end(), {"--device", o.device});
    if (name == "joint_io" && !o.joint_device.empty())
      argv.insert(argv.end(), {"--device", o.joint_device});
    // Recorded: its writers wait for the recorder's readers too (run_main.cc). Not behind
    // imp_bridge: there the bridge's reader stands for every reader of the other side.
    if (!o.record.empty() && !Bridged(o, name)) argv.insert(argv.end(), {"--observers", "1"});
    if (o.wall() && o.stall_probe)  // the times of its misses, for their attribution
      argv.insert(argv.end(), {"--miss-timeline", MissTimelinePath(LogPrefix(o, law), name)});
    specs.push_back(Launched(o, law, name, argv));
    if (name == "plant" && o.netft()) {  // the box, before its client, on its host's vendor
      std::vector<std::string> box = Common(o, bin_dir, kNetFtEmulator, o.VendorOf("force_sensor"));
      box.insert(box.end(), o.emulator_args.begin(), o.emulator_args.end());
      specs.push_back(Launched(o, law, kNetFtEmulator, box));
    }
    if (name == "plant" && o.udp_image()) {  // the I/O box before joint_io, its client
      std::vector<std::string> box = Common(o, bin_dir, kUdpImageEmulator, o.VendorOf("joint_io"));
      box.insert(box.end(), o.joint_emulator_args.begin(), o.joint_emulator_args.end());
      specs.push_back(Launched(o, law, kUdpImageEmulator, box));
    }
  }
  return specs;
}

std::vector<std::string> StopOrder() {
  return {contract::kStopOrder.begin(), contract::kStopOrder.end()};
}

std::vector<std::string> RecorderOptions(const RunOptions& o, const std::string& tool) {
  std::vector<std::string> common = {
      "--config", o.config,   "--qos",          o.qos,      "--clock",
      o.clock,    "--vendor", o.VendorOf(tool), "--domain", std::to_string(o.domain)};
  if (!o.security.empty()) {
    common.insert(common.end(), {"--security", SecurityFolder(o, "recorder")});
  }
  if (!o.interface_address.empty())
    common.insert(common.end(), {"--interface", o.interface_address});
  for (const std::string& peer : o.peers) common.insert(common.end(), {"--peer", peer});
  for (const std::string& server : o.discovery_servers) {
    common.insert(common.end(), {"--discovery-server", server});
  }
  // With a discovery server, the processes of another vendor publish through imp_bridge.
  const std::size_t bridged = BridgedComponents(o).size();
  if (bridged > 0) common.insert(common.end(), {"--bridged", std::to_string(bridged)});
  return common;
}

bool Bridged(const RunOptions& o, const std::string& name) {
  return !o.discovery_servers.empty() && o.VendorOf(name) != o.default_vendor;
}

std::vector<std::string> BridgedComponents(const RunOptions& o) {
  std::vector<std::string> names;
  for (const std::string& name : SystemComponents()) {
    if (Bridged(o, name)) names.push_back(name);
  }
  return names;
}

std::string LogPrefix(const RunOptions& o, const Law& law) {
  return o.logs + "/" + LawName(law) + "_";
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

}  // namespace imp::tools
