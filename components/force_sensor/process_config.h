#pragma once
// What imp_force_sensor loads from the system file: `force_sensor:` (absent: the defaults),
// besides the `timing:` every process shares. Nothing of the other sections.

#include <string>

#include "force_sensor/force_sensor.h"
#include "force_sensor/netft_device.h"
#include "imp/system_file.h"

namespace imp {

/// Which ForceTorqueDevice the process reads.
enum class FtDeviceKind { kSim, kNetFt };
/// "sim" or "netft"; throws imp::Error naming the value otherwise.
FtDeviceKind ParseFtDeviceKind(const std::string& name);
const char* FtDeviceKindName(FtDeviceKind kind);

/// `force_sensor.device`, `force_sensor.stale_after_ms` and `force_sensor.netft`.
struct FtDeviceConfig {
  FtDeviceKind kind = FtDeviceKind::kSim;
  /// Wall clock: a device sample older than this is stale and no longer published, so that the
  /// controller's age check (controller.safety.max_age_periods) reacts to a silent device.
  double stale_after_ms = 10.0;
  NetFtConfig netft;
};

struct ForceSensorProcessConfig {
  ForceSensorConfig sensor;
  FtDeviceConfig device;
};

ForceSensorConfig LoadForceSensorConfig(const SystemFile& file);
/// The device part; `device_override` (--device, "" none) replaces `force_sensor.device`.
FtDeviceConfig LoadFtDeviceConfig(const SystemFile& file, const std::string& device_override);
ForceSensorProcessConfig LoadForceSensorProcessConfig(const SystemFile& file,
                                                      const std::string& device_override);

}  // namespace imp
