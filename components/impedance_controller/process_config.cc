#include "impedance_controller/process_config.h"

namespace imp {

ControllerConfig LoadControllerConfig(const SystemFile& file, const std::string& law_override) {
  return LoadControllerConfig(file.root()["controller"], file.timing().h_s, law_override);
}

ControllerProcessConfig LoadControllerProcessConfig(const SystemFile& file,
                                                    const std::string& law_override) {
  ControllerProcessConfig c{file.LoadRobot(), LoadControllerConfig(file, law_override), {}};
  c.hold = LoadSafeHoldConfig(file.Section("joint_io"));
  CheckControllerDesign(c.controller, c.nominal, file.root()["controller"].Where());
  return c;
}

}  // namespace imp
