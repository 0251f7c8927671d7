#pragma once

// Conversions between the value structs of messages.h and the fastddsgen-generated classes, and
// the mapping from value type to generated type and TopicDataType.

#include "imp/contract/messages.h"
#include "imp_idl_fastdds/impedance.h"
#include "imp_idl_fastdds/impedancePubSubTypes.h"

namespace imp::transport::fastdds_backend {

/// Generated class and TopicDataType of value type V.
template <class V>
struct DdsTypes;

#define IMP_FASTDDS_TYPES(Type)                           \
  template <>                                             \
  struct DdsTypes<msg::Type> {                            \
    using Data = ::imp_msgs::Type;                        \
    using PubSub = ::imp_msgs::Type##PubSubType;          \
  };                                                      \
  void ToDds(const msg::Type& in, ::imp_msgs::Type& out); \
  void FromDds(const ::imp_msgs::Type& in, msg::Type& out)

IMP_FASTDDS_TYPES(JointState);
IMP_FASTDDS_TYPES(JointCommand);
IMP_FASTDDS_TYPES(Wrench);
IMP_FASTDDS_TYPES(CartesianSetpoint);
IMP_FASTDDS_TYPES(ControllerState);
IMP_FASTDDS_TYPES(ModeCommand);
IMP_FASTDDS_TYPES(Diagnostics);
IMP_FASTDDS_TYPES(PlantJoints);
IMP_FASTDDS_TYPES(PlantWrench);
IMP_FASTDDS_TYPES(ActuatorCommand);
IMP_FASTDDS_TYPES(PlantTruth);

#undef IMP_FASTDDS_TYPES

}  // namespace imp::transport::fastdds_backend
