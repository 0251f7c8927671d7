#include "joint_io/process_config.h"

namespace imp {

JointIoConfig LoadJointIoConfig(const SystemFile& file) {
  const double h_s = file.timing().h_s;
  const auto section = file.Section("joint_io");
  JointIoConfig c = section ? LoadJointIoConfig(*section, h_s) : JointIoConfig{};
  c.h_s = h_s;
  return c;
}

JointIoProcessConfig LoadJointIoProcessConfig(const SystemFile& file) {
  return {file.LoadRobot(), LoadJointIoConfig(file)};
}

}  // namespace imp
