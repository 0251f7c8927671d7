#pragma once
// Loading the arm's constant parameters from a YAML section (e.g. `robot:`).

#include "imp/arm_model.h"
#include "imp/config_node.h"

namespace imp {

/// Reads every TwoLinkParameters field (missing keys keep the CICESE arm's values) and validates
/// them; unknown keys and non-physical values throw imp::Error with file, line and key.
TwoLinkParameters LoadTwoLinkParameters(const ConfigNode& section);

}  // namespace imp
