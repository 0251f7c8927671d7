#pragma once
// What imp_impedance_controller loads from the system file: `robot:` (the nominal model of the
// law, eq. 14), `controller:` and, of `joint_io:`, only the two keys of its own safe hold
// (tau_limit_Nm, safety.damping_Nms_rad), besides `timing:`. Nothing else of the other sections.

#include <string>

#include "imp/arm_model.h"
#include "imp/safe_hold.h"
#include "imp/system_file.h"
#include "impedance_controller/impedance_controller.h"

namespace imp {

/// `controller:` (required) with h_s from `timing.h_s`; `law_override` as LoadControllerConfig.
ControllerConfig LoadControllerConfig(const SystemFile& file, const std::string& law_override);

struct ControllerProcessConfig {
  TwoLinkParameters nominal;  ///< `robot:`
  ControllerConfig controller;
  SafeHoldConfig hold;  ///< The safe hold after `controller.safety.event_limit` input events.
};

ControllerProcessConfig LoadControllerProcessConfig(const SystemFile& file,
                                                    const std::string& law_override);

}  // namespace imp
