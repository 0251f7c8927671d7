#pragma once
// The Law enum of a control law's registry name: ControllerState carries both (law, law_name).

#include <string_view>

#include "imp/contract/messages.h"

namespace imp::contract {

/// The enum value of the law registered as `name`; LAW_OTHER for a law registered outside the
/// enum (a user's law, e.g. a potential of the design tool).
inline msg::Law LawOf(std::string_view name) {
  return msg::EnumFromName<msg::Law>(name).value_or(msg::Law::kOther);
}

}  // namespace imp::contract
