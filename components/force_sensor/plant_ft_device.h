#pragma once
// ForceTorqueDevice backed by the simulated plant's F/T sensor model (sim/plant_wrench).

#include <string>

#include "force_sensor/ft_device.h"
#include "imp/contract/qos_profile.h"
#include "imp/transport/transport.h"
#include "runtime/mailbox.h"

namespace imp {

class PlantFtDevice : public ForceTorqueDevice {
 public:
  PlantFtDevice(transport::Participant& participant, const contract::QosProfile& qos);

  std::string Describe() const override { return "F/T device (sim/plant_wrench)"; }
  bool Ready() override { return reader_.MatchedWriters() >= 1; }
  void Start() override {}  // the plant streams from the run command on
  void Stop() override {}
  bool Bias() override { return false; }
  std::optional<FtSample> Latest() override;
  std::optional<FtSample> WaitNext(std::uint64_t seen, std::chrono::nanoseconds timeout) override;
  FtDeviceStatus Status() override;

 private:
  runtime::Notifier notifier_;
  runtime::Mailbox<msg::PlantWrench> samples_{&notifier_};
  transport::Reader<msg::PlantWrench> reader_;  // last member: no callback outlives the mailbox
};

}  // namespace imp
