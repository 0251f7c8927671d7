#pragma once

// Dispatch from a run-time MessageType to its value type, for code that handles every message
// type generically (backends, recorder, replay).

#include "imp/transport/messages.h"
#include "imp/transport/transport.h"

namespace imp::transport {

/// Carries a value type through a generic lambda.
template <class T>
struct TypeTag {
  using type = T;
};

/// Calls `f(TypeTag<V>{})` with the value type V that `type` names.
template <class F>
decltype(auto) VisitMessageType(MessageType type, F&& f) {
  switch (type) {
    case MessageType::kJointState:
      return f(TypeTag<JointState>{});
    case MessageType::kJointCommand:
      return f(TypeTag<JointCommand>{});
    case MessageType::kWrench:
      return f(TypeTag<Wrench>{});
    case MessageType::kCartesianSetpoint:
      return f(TypeTag<CartesianSetpoint>{});
    case MessageType::kControllerState:
      return f(TypeTag<ControllerState>{});
    case MessageType::kModeCommand:
      return f(TypeTag<ModeCommand>{});
    case MessageType::kDiagnostics:
      return f(TypeTag<Diagnostics>{});
    case MessageType::kPlantJoints:
      return f(TypeTag<PlantJoints>{});
    case MessageType::kPlantWrench:
      return f(TypeTag<PlantWrench>{});
    case MessageType::kActuatorCommand:
      return f(TypeTag<ActuatorCommand>{});
    case MessageType::kPlantTruth:
      return f(TypeTag<PlantTruth>{});
  }
  throw TransportError("unknown message type");
}

}  // namespace imp::transport
