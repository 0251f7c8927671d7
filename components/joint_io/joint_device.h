#pragma once
// The hardware side of joint_io: encoders in, amplifier torques out, through the C ABI of
// joint_device_abi.h. A JointDevice owns one device created from an ImpJointDeviceApi table:
// a plug-in's (device_plugin.h: dlopen) or the simulated plant's (plant_device.h), so both go
// through the same calls and checks.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "imp/error.h"
#include "imp/signals.h"
#include "joint_io/joint_device_abi.h"

namespace imp {

/// One encoder sample with the device's sequence number, sample time and fault bits.
struct DeviceSample {
  std::uint64_t seq = 0;
  double t_s = 0.0;
  JointReading reading;
  bool valid = true;  ///< False: a corrupt (non-finite, absurd) reading that must not be used.
  std::uint32_t faults = 0;    ///< IMP_JOINT_FAULT_* (e-stop, amplifier, encoder, link); 0 healthy.
  std::uint64_t received = 0;  ///< Samples received so far (WaitNext's `seen`).
};

/// `joint_io.device.params` as key/value texts, in file order.
using DeviceParams = std::vector<std::pair<std::string, std::string>>;

/// A device refused at creation or self-check, with the device's own reason; `key()` names the
/// param it is about ("" if none). One of the project's imp::Error.
class DeviceRefused : public Error {
 public:
  DeviceRefused(std::string key, const std::string& reason) : Error(reason), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// One device behind the C ABI; every call is one call through the table.
class JointDevice {
 public:
  /// Creates the device; `library` keeps a plug-in loaded while the device lives. Throws
  /// DeviceRefused (the device's own error text).
  JointDevice(const ImpJointDeviceApi& api, const ImpJointDeviceHost& host,
              const DeviceParams& params, std::shared_ptr<void> library = nullptr);
  ~JointDevice();
  JointDevice(const JointDevice&) = delete;
  JointDevice& operator=(const JointDevice&) = delete;

  /// The start-up self-check; throws DeviceRefused with the device's reason.
  void SelfCheck();
  bool Ready();
  /// Amplifiers on or off; false if the device refused.
  bool Enable(bool on);
  /// The newest sample, if any has arrived.
  std::optional<DeviceSample> Latest();
  /// Waits up to `timeout` for a sample newer than the `seen`-th; returns it if one came.
  std::optional<DeviceSample> WaitNext(std::uint64_t seen, std::chrono::nanoseconds timeout);
  /// Sends the (already saturated) torque answering sample `seq` to the amplifiers.
  void Apply(std::uint64_t seq, const Vec2& tau_Nm);
  std::uint64_t TransportMissed();
  std::string Describe();

 private:
  const ImpJointDeviceApi& api_;
  std::shared_ptr<void> library_;  // destroyed after device_ (declared before it)
  ImpJointDevice* device_ = nullptr;
};

/// The fault bits as words ("e-stop, amplifier fault"); "none" for 0.
std::string DeviceFaultNames(std::uint32_t faults);

/// Every function of a table present and its version and size this joint_io's; else the
/// reason (empty: usable). `origin` names the table in the reason.
std::string CheckDeviceApi(const ImpJointDeviceApi& api, const std::string& origin);

}  // namespace imp
