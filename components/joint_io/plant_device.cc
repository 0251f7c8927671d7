#include "joint_io/plant_device.h"

#include "imp/contract/topics.h"
#include "wire/convert.h"
#include "wire/inbound.h"

namespace imp {
namespace {

DeviceSample ToSample(const msg::PlantJoints& m) {
  return {m.header.seq, m.t_s, wire::FromMessage(m), wire::ValidPlantJoints(m)};
}

}  // namespace

PlantJointDevice::PlantJointDevice(transport::Participant& participant,
                                   const contract::QosProfile& qos, const std::string& source)
    : reader_(participant.CreateReader<msg::PlantJoints>(
          contract::kPlantJoints, qos.periodic,
          [this](const msg::PlantJoints& m) { samples_.Put(m); })),
      writer_(
          participant.CreateWriter<msg::ActuatorCommand>(contract::kActuatorCommand, qos.periodic)),
      source_(source) {}

std::optional<DeviceSample> PlantJointDevice::Latest() {
  const auto m = samples_.Latest();
  if (!m) return std::nullopt;
  return ToSample(*m);
}

std::optional<DeviceSample> PlantJointDevice::WaitNext(std::uint64_t seen,
                                                       std::chrono::nanoseconds timeout) {
  std::optional<DeviceSample> out;
  notifier_.WaitFor(
      [&] {
        if (samples_.CountLocked() <= seen) return false;
        out = ToSample(*samples_.LatestLocked());
        return true;
      },
      timeout);
  return out;
}

void PlantJointDevice::Apply(std::uint64_t seq, const Vec2& tau_Nm) {
  msg::ActuatorCommand c;
  c.header = wire::MakeHeader(seq, 0, source_);
  c.answered_seq = seq;
  c.tau_Nm = wire::ToArray(tau_Nm);
  writer_.Write(c);
}

}  // namespace imp
