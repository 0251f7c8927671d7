#include "joint_io/plant_device.h"

#include "wire/convert.h"
#include "wire/inbound.h"
#include "wire/topics.h"

namespace imp {
namespace {

DeviceSample ToSample(const transport::PlantJoints& m) {
  return {m.header.seq, m.t_s, wire::FromMessage(m), wire::ValidPlantJoints(m)};
}

}  // namespace

PlantJointDevice::PlantJointDevice(transport::Participant& participant,
                                   const runtime::QosProfile& qos, const std::string& source)
    : reader_(participant.CreateReader<transport::PlantJoints>(
          wire::kPlantJoints, qos.periodic,
          [this](const transport::PlantJoints& m) { samples_.Put(m); })),
      writer_(participant.CreateWriter<transport::ActuatorCommand>(wire::kActuatorCommand,
                                                                   qos.periodic)),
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
  transport::ActuatorCommand c;
  c.header = wire::MakeHeader(seq, 0, source_);
  c.answered_seq = seq;
  c.tau_Nm = wire::ToArray(tau_Nm);
  writer_.Write(c);
}

}  // namespace imp
