#pragma once
// What imp_force_sensor loads from the system file: `force_sensor:` (absent: the defaults),
// besides the `timing:` every process shares. Nothing of the other sections.

#include "force_sensor/force_sensor.h"
#include "imp/system_file.h"

namespace imp {

ForceSensorConfig LoadForceSensorConfig(const SystemFile& file);

}  // namespace imp
