#pragma once
// The simulated plant's joint device (sim/plant_joints in, sim/actuator_command out), as an
// ImpJointDeviceApi table: joint_io reaches it through exactly the calls and checks a plug-in
// gets (joint_device.h); only its creation differs: it needs joint_io's DDS participant, given
// as the host context, so it is built in rather than loaded.

#include <string>

#include "imp/contract/qos_profile.h"
#include "imp/transport/transport.h"
#include "joint_io/joint_device_abi.h"

namespace imp {

/// ImpJointDeviceHost.context of the plant device.
struct PlantDeviceContext {
  transport::Participant* participant = nullptr;
  const contract::QosProfile* qos = nullptr;
  std::string source;  ///< This process's name (the ActuatorCommand's header.source).
  /// --observers: readers the ActuatorCommand writer waits for beyond the plant's.
  int observers = 0;
};

/// The plant device's table (`joint_io.device: {kind: plant}`, the default); no params.
const ImpJointDeviceApi& PlantDeviceApi();

}  // namespace imp
