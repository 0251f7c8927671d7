#pragma once

// Dispatch from a run-time MessageType to its value type, for code that handles every message
// type generically (backends, recorder, replay).

#include "imp/contract/messages.h"
#include "imp/transport/transport.h"

namespace imp::transport {

/// Carries a value type through a generic lambda.
template <class T>
struct TypeTag {
  using type = T;
};

/// Calls `f(TypeTag<V>{})` with the value type V that `type` names.
template <class F>
decltype(auto) VisitMessageType(msg::MessageType type, F&& f) {
  switch (type) {
    case msg::MessageType::kJointState:
      return f(TypeTag<msg::JointState>{});
    case msg::MessageType::kJointCommand:
      return f(TypeTag<msg::JointCommand>{});
    case msg::MessageType::kWrench:
      return f(TypeTag<msg::Wrench>{});
    case msg::MessageType::kCartesianSetpoint:
      return f(TypeTag<msg::CartesianSetpoint>{});
    case msg::MessageType::kControllerState:
      return f(TypeTag<msg::ControllerState>{});
    case msg::MessageType::kModeCommand:
      return f(TypeTag<msg::ModeCommand>{});
    case msg::MessageType::kDiagnostics:
      return f(TypeTag<msg::Diagnostics>{});
    case msg::MessageType::kPlantJoints:
      return f(TypeTag<msg::PlantJoints>{});
    case msg::MessageType::kPlantWrench:
      return f(TypeTag<msg::PlantWrench>{});
    case msg::MessageType::kActuatorCommand:
      return f(TypeTag<msg::ActuatorCommand>{});
    case msg::MessageType::kPlantTruth:
      return f(TypeTag<msg::PlantTruth>{});
  }
  throw TransportError("unknown message type");
}

}  // namespace imp::transport
