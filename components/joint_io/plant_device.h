#pragma once
// JointDevice backed by the simulated plant's raw I/O topics (sim/plant_joints in,
// sim/actuator_command out).

#include <string>

#include "imp/contract/qos_profile.h"
#include "imp/transport/transport.h"
#include "joint_io/joint_device.h"
#include "runtime/mailbox.h"

namespace imp {

class PlantJointDevice : public JointDevice {
 public:
  PlantJointDevice(transport::Participant& participant, const contract::QosProfile& qos,
                   const std::string& source);
  std::optional<DeviceSample> Latest() override;
  std::optional<DeviceSample> WaitNext(std::uint64_t seen,
                                       std::chrono::nanoseconds timeout) override;
  std::uint64_t received() override { return samples_.count(); }
  void Apply(std::uint64_t seq, const Vec2& tau_Nm) override;

  bool Matched() const { return reader_.MatchedWriters() >= 1 && writer_.MatchedReaders() >= 1; }
  std::uint64_t DeadlineMissed() const { return reader_.RequestedDeadlineMissed(); }

 private:
  runtime::Notifier notifier_;
  runtime::Mailbox<msg::PlantJoints> samples_{&notifier_};
  transport::Reader<msg::PlantJoints> reader_;
  transport::Writer<msg::ActuatorCommand> writer_;
  std::string source_;
};

}  // namespace imp
