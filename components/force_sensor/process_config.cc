#include "force_sensor/process_config.h"

#include <arpa/inet.h>

#include <cstdlib>

#include "imp/error.h"

namespace imp {
namespace {

NetFtConfig LoadNetFtConfig(const ConfigNode& n) {
  n.AllowOnly({"address", "port", "counts_per_force", "counts_per_torque", "status_error_mask",
               "bias_on_start", "restart_after_ms"});
  NetFtConfig c;
  c.address = n.GetString("address", c.address);
  in_addr parsed{};
  if (inet_pton(AF_INET, c.address.c_str(), &parsed) != 1) {
    n["address"].Fail("'" + c.address + "' is not an IPv4 address");
  }
  c.port = n.GetInt("port", c.port);
  if (c.port < 1 || c.port > 65535) n["port"].Fail("must be 1..65535");
  c.calibration.counts_per_force = n.GetDouble("counts_per_force", c.calibration.counts_per_force);
  if (c.calibration.counts_per_force <= 0) n["counts_per_force"].Fail("must be positive");
  c.calibration.counts_per_torque =
      n.GetDouble("counts_per_torque", c.calibration.counts_per_torque);
  if (c.calibration.counts_per_torque <= 0) n["counts_per_torque"].Fail("must be positive");
  if (n.Has("status_error_mask")) {
    const std::string text = n["status_error_mask"].AsString();
    char* end = nullptr;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 0);
    if (text.empty() || *end != '\0' || text[0] == '-' || v > 0xFFFFFFFFull) {
      n["status_error_mask"].Fail("expected a 32-bit mask (e.g. 0xFFFFFFFF), got '" + text + "'");
    }
    c.status_error_mask = static_cast<std::uint32_t>(v);
  }
  c.bias_on_start = n.GetBool("bias_on_start", c.bias_on_start);
  c.restart_after_ms = n.GetDouble("restart_after_ms", c.restart_after_ms);
  if (c.restart_after_ms <= 0) n["restart_after_ms"].Fail("must be positive");
  return c;
}

}  // namespace

FtDeviceKind ParseFtDeviceKind(const std::string& name) {
  if (name == "sim") return FtDeviceKind::kSim;
  if (name == "netft") return FtDeviceKind::kNetFt;
  throw Error("unknown F/T device '" + name + "' (expected sim or netft)");
}

const char* FtDeviceKindName(FtDeviceKind kind) {
  return kind == FtDeviceKind::kNetFt ? "netft" : "sim";
}

ForceSensorConfig LoadForceSensorConfig(const SystemFile& file) {
  const auto section = file.Section("force_sensor");
  return section ? LoadForceSensorConfig(*section) : ForceSensorConfig{};
}

FtDeviceConfig LoadFtDeviceConfig(const SystemFile& file, const std::string& device_override) {
  FtDeviceConfig c;
  const auto section = file.Section("force_sensor");
  if (section) {
    const ConfigNode& n = *section;
    if (n.Has("device")) {
      const std::string name = n["device"].AsString();
      if (name != "sim" && name != "netft")
        n["device"].Fail("expected sim or netft, got '" + name + "'");
      c.kind = ParseFtDeviceKind(name);
    }
    c.stale_after_ms = n.GetDouble("stale_after_ms", c.stale_after_ms);
    if (c.stale_after_ms <= 0) n["stale_after_ms"].Fail("must be positive");
    if (n.Has("netft")) c.netft = LoadNetFtConfig(n["netft"]);
  }
  if (!device_override.empty()) c.kind = ParseFtDeviceKind(device_override);
  return c;
}

ForceSensorProcessConfig LoadForceSensorProcessConfig(const SystemFile& file,
                                                      const std::string& device_override) {
  return {LoadForceSensorConfig(file), LoadFtDeviceConfig(file, device_override)};
}

}  // namespace imp
