// IDL type names of the message types and the embedded IDL text.

#include <array>
#include <string_view>

#include "imp/transport/cdr.h"
#include "imp/transport/visit.h"
#include "impedance_idl_text.h"  // generated from idl/impedance.idl into the build tree

namespace imp::transport {

std::string_view TypeName(msg::MessageType type) {
  return VisitMessageType(type, [](auto tag) -> std::string_view {
    return msg::MessageTraits<typename decltype(tag)::type>::kTypeName;
  });
}

const std::vector<msg::MessageType>& AllMessageTypes() {
  static const std::vector<msg::MessageType> kAll = {
      msg::MessageType::kJointState,      msg::MessageType::kJointCommand,
      msg::MessageType::kWrench,          msg::MessageType::kCartesianSetpoint,
      msg::MessageType::kControllerState, msg::MessageType::kModeCommand,
      msg::MessageType::kDiagnostics,     msg::MessageType::kPlantJoints,
      msg::MessageType::kPlantWrench,     msg::MessageType::kActuatorCommand,
      msg::MessageType::kPlantTruth};
  return kAll;
}

std::optional<msg::MessageType> MessageTypeFromName(std::string_view name) {
  for (msg::MessageType type : AllMessageTypes()) {
    if (TypeName(type) == name) return type;
  }
  return std::nullopt;
}

std::string_view ImpedanceIdl() { return detail::kImpedanceIdlText; }

}  // namespace imp::transport
