#include "joint_io/plant_device.h"

#include <cstdio>

#include "imp/contract/topics.h"
#include "runtime/mailbox.h"
#include "wire/convert.h"
#include "wire/inbound.h"

// The opaque device of the ABI: the plant's DDS reader of samples and writer of torques.
struct ImpJointDevice {
  explicit ImpJointDevice(const imp::PlantDeviceContext& c)
      : reader(c.participant->CreateReader<imp::msg::PlantJoints>(
            imp::contract::kPlantJoints, c.qos->periodic,
            [this](const imp::msg::PlantJoints& m) { samples.Put(m); })),
        writer(c.participant->CreateWriter<imp::msg::ActuatorCommand>(
            imp::contract::kActuatorCommand, c.qos->periodic)),
        source(c.source),
        observers(c.observers) {}

  imp::runtime::Notifier notifier;
  imp::runtime::Mailbox<imp::msg::PlantJoints> samples{&notifier};
  imp::transport::Reader<imp::msg::PlantJoints> reader;
  imp::transport::Writer<imp::msg::ActuatorCommand> writer;
  std::string source;
  int observers = 0;  // readers the writer waits for beyond the plant's (--observers)
};

namespace imp {
namespace {

void ToSample(const msg::PlantJoints& m, std::uint64_t received, ImpJointSample* out) {
  out->seq = m.header.seq;
  out->t_s = m.t_s;
  out->q_rad[0] = m.q_rad[0];
  out->q_rad[1] = m.q_rad[1];
  out->qd_rad_s[0] = m.has_velocity ? m.qd_rad_s[0] : 0.0;
  out->qd_rad_s[1] = m.has_velocity ? m.qd_rad_s[1] : 0.0;
  out->flags = (wire::ValidPlantJoints(m) ? IMP_JOINT_SAMPLE_VALID : 0u) |
               (m.has_velocity ? IMP_JOINT_SAMPLE_HAS_VELOCITY : 0u);
  out->faults = 0;  // the simulated plant has no amplifier or encoder faults of its own
  out->received = received;
}

ImpJointDevice* Create(const ImpJointDeviceHost* host, const ImpJointDeviceParam*,
                       std::size_t param_count, char* error, std::size_t error_size) {
  const auto* context = static_cast<const PlantDeviceContext*>(host->context);
  if (context == nullptr || context->participant == nullptr) {
    std::snprintf(error, error_size, "the plant device needs joint_io's DDS participant");
    return nullptr;
  }
  if (param_count != 0) {
    std::snprintf(error, error_size, "the plant device takes no params");
    return nullptr;
  }
  return new ImpJointDevice(*context);
}

void Destroy(ImpJointDevice* d) { delete d; }

int SelfCheck(ImpJointDevice*, char*, std::size_t) { return 0; }

int Ready(ImpJointDevice* d) {
  return d->reader.MatchedWriters() >= 1 && d->writer.MatchedReaders() >= 1 + d->observers ? 1 : 0;
}

int Enable(ImpJointDevice*, int) { return 0; }  // the plant's amplifiers are always on

int Latest(ImpJointDevice* d, ImpJointSample* out) {
  const auto m = d->samples.Latest();
  if (!m) return 0;
  ToSample(*m, d->samples.count(), out);
  return 1;
}

int WaitNext(ImpJointDevice* d, std::uint64_t seen, std::int64_t timeout_ns, ImpJointSample* out) {
  bool got = false;
  d->notifier.WaitFor(
      [&] {
        if (d->samples.CountLocked() <= seen) return false;
        ToSample(*d->samples.LatestLocked(), d->samples.CountLocked(), out);
        got = true;
        return true;
      },
      std::chrono::nanoseconds(timeout_ns));
  return got ? 1 : 0;
}

void WriteTorque(ImpJointDevice* d, std::uint64_t seq, const double tau_Nm[2]) {
  msg::ActuatorCommand c;
  c.header = wire::MakeHeader(seq, 0, d->source);
  c.answered_seq = seq;
  c.tau_Nm = {tau_Nm[0], tau_Nm[1]};
  d->writer.Write(c);
}

std::uint64_t TransportMissed(ImpJointDevice* d) { return d->reader.RequestedDeadlineMissed(); }

void Describe(ImpJointDevice*, char* text, std::size_t size) {
  std::snprintf(text, size, "plant I/O (sim/plant_joints, sim/actuator_command)");
}

constexpr const char* kNoParams[] = {nullptr};

}  // namespace

const ImpJointDeviceApi& PlantDeviceApi() {
  static const ImpJointDeviceApi api = {IMP_JOINT_DEVICE_ABI_VERSION,
                                        sizeof(ImpJointDeviceApi),
                                        "plant",
                                        kNoParams,
                                        Create,
                                        Destroy,
                                        SelfCheck,
                                        Ready,
                                        Enable,
                                        Latest,
                                        WaitNext,
                                        WriteTorque,
                                        TransportMissed,
                                        Describe};
  return api;
}

}  // namespace imp
