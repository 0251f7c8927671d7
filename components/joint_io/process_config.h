#pragma once
// What imp_joint_io loads from the system file: `robot:` (the safety monitor's gravity model)
// and `joint_io:` (absent: the defaults), besides `timing:`. Nothing of the other sections.

#include "imp/arm_model.h"
#include "imp/system_file.h"
#include "joint_io/joint_io.h"

namespace imp {

/// `joint_io:` with h_s from `timing.h_s`.
JointIoConfig LoadJointIoConfig(const SystemFile& file);

struct JointIoProcessConfig {
  TwoLinkParameters nominal;  ///< `robot:`
  JointIoConfig joint_io;     ///< `joint_io:`, h_s = `timing.h_s`
};

JointIoProcessConfig LoadJointIoProcessConfig(const SystemFile& file);

}  // namespace imp
