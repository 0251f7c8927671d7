// IDL type names of the message types and the embedded IDL text.

#include <array>
#include <string_view>

#include "imp/transport/cdr.h"
#include "imp/transport/visit.h"
#include "impedance_idl_text.h"  // generated from idl/impedance.idl into the build tree

namespace imp::transport {

std::string_view TypeName(MessageType type) {
  return VisitMessageType(type, [](auto tag) -> std::string_view {
    return MessageTraits<typename decltype(tag)::type>::kTypeName;
  });
}

const std::vector<MessageType>& AllMessageTypes() {
  static const std::vector<MessageType> kAll = {
      MessageType::kJointState,        MessageType::kJointCommand,    MessageType::kWrench,
      MessageType::kCartesianSetpoint, MessageType::kControllerState, MessageType::kModeCommand,
      MessageType::kDiagnostics,       MessageType::kPlantJoints,     MessageType::kPlantWrench,
      MessageType::kActuatorCommand,   MessageType::kPlantTruth};
  return kAll;
}

std::optional<MessageType> MessageTypeFromName(std::string_view name) {
  for (MessageType type : AllMessageTypes()) {
    if (TypeName(type) == name) return type;
  }
  return std::nullopt;
}

std::string_view ImpedanceIdl() { return detail::kImpedanceIdlText; }

}  // namespace imp::transport
