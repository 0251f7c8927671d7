#include "force_sensor/plant_ft_device.h"

#include "imp/contract/topics.h"
#include "wire/convert.h"

namespace imp {
namespace {

FtSample ToSample(const msg::PlantWrench& m, std::uint64_t arrival_ns, std::uint64_t delivered) {
  FtSample s;
  s.delivered = delivered;
  s.seq = m.header.seq;
  s.t_s = m.t_s;
  s.arrival_ns = arrival_ns;
  s.raw = wire::FromMessage(m);
  return s;
}

}  // namespace

PlantFtDevice::PlantFtDevice(transport::Participant& participant, const contract::QosProfile& qos)
    : reader_(participant.CreateReader<msg::PlantWrench>(
          contract::kPlantWrench, qos.periodic,
          [this](const msg::PlantWrench& m) { samples_.Put(m); })) {}

std::optional<FtSample> PlantFtDevice::Latest() {
  std::lock_guard<std::mutex> lock(notifier_.mutex());
  const auto& m = samples_.LatestLocked();
  if (!m) return std::nullopt;
  return ToSample(*m, samples_.ArrivalLocked(), samples_.CountLocked());
}

std::optional<FtSample> PlantFtDevice::WaitNext(std::uint64_t seen,
                                                std::chrono::nanoseconds timeout) {
  std::optional<FtSample> out;
  notifier_.WaitFor(
      [&] {
        if (samples_.CountLocked() <= seen) return false;
        out = ToSample(*samples_.LatestLocked(), samples_.ArrivalLocked(), samples_.CountLocked());
        return true;
      },
      timeout);
  return out;
}

FtDeviceStatus PlantFtDevice::Status() {
  FtDeviceStatus s;
  s.streaming = true;
  s.samples = samples_.count();
  s.deadline_missed = reader_.RequestedDeadlineMissed();
  return s;
}

}  // namespace imp
