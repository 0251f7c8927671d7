#include "force_sensor/process_config.h"

namespace imp {

ForceSensorConfig LoadForceSensorConfig(const SystemFile& file) {
  const auto section = file.Section("force_sensor");
  return section ? LoadForceSensorConfig(*section) : ForceSensorConfig{};
}

}  // namespace imp
