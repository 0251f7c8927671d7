#include "joint_io/joint_device.h"

#include <array>
#include <cmath>

namespace imp {
namespace {

constexpr std::size_t kErrorSize = 512;

// "KEY: reason" → {KEY, reason} when KEY is one of the device's params; else {"", text}.
DeviceRefused Refusal(const ImpJointDeviceApi& api, const char* text) {
  const std::string message = text[0] != '\0' ? text : "(the device gave no reason)";
  const std::size_t colon = message.find(": ");
  if (colon != std::string::npos && api.param_names != nullptr) {
    for (const char* const* name = api.param_names; *name != nullptr; ++name) {
      if (message.compare(0, colon, *name) == 0) return {*name, message.substr(colon + 2)};
    }
  }
  return {"", message};
}

DeviceSample ToSample(const ImpJointSample& s) {
  DeviceSample out;
  out.seq = s.seq;
  out.t_s = s.t_s;
  out.reading.q_rad = Vec2(s.q_rad[0], s.q_rad[1]);
  if ((s.flags & IMP_JOINT_SAMPLE_HAS_VELOCITY) != 0)
    out.reading.qd_rad_s = Vec2(s.qd_rad_s[0], s.qd_rad_s[1]);
  // The device's own verdict, and never a non-finite number past this boundary.
  out.valid = (s.flags & IMP_JOINT_SAMPLE_VALID) != 0 && std::isfinite(s.t_s) &&
              out.reading.q_rad.allFinite() &&
              (!out.reading.qd_rad_s || out.reading.qd_rad_s->allFinite());
  out.faults = s.faults;
  out.received = s.received;
  return out;
}

}  // namespace

std::string CheckDeviceApi(const ImpJointDeviceApi& api, const std::string& origin) {
  if (api.abi_version != IMP_JOINT_DEVICE_ABI_VERSION) {
    return origin + ": device ABI version " + std::to_string(api.abi_version) +
           " in its table, this joint_io speaks version " +
           std::to_string(IMP_JOINT_DEVICE_ABI_VERSION);
  }
  if (api.size != sizeof(ImpJointDeviceApi)) {
    return origin + ": device table of " + std::to_string(api.size) + " bytes, expected " +
           std::to_string(sizeof(ImpJointDeviceApi)) +
           " (built against another joint_device_abi.h)";
  }
  const std::array<std::pair<const char*, bool>, 12> members = {{
      {"name", api.name != nullptr},
      {"param_names", api.param_names != nullptr},
      {"create", api.create != nullptr},
      {"destroy", api.destroy != nullptr},
      {"self_check", api.self_check != nullptr},
      {"ready", api.ready != nullptr},
      {"enable", api.enable != nullptr},
      {"latest", api.latest != nullptr},
      {"wait_next", api.wait_next != nullptr},
      {"write_torque", api.write_torque != nullptr},
      {"transport_missed", api.transport_missed != nullptr},
      {"describe", api.describe != nullptr},
  }};
  for (const auto& [name, present] : members) {
    if (!present) return origin + ": device table has no '" + name + "' (every member is required)";
  }
  return "";
}

JointDevice::JointDevice(const ImpJointDeviceApi& api, const ImpJointDeviceHost& host,
                         const DeviceParams& params, std::shared_ptr<void> library)
    : api_(api), library_(std::move(library)) {
  std::vector<ImpJointDeviceParam> c_params;
  c_params.reserve(params.size());
  for (const auto& [key, value] : params) c_params.push_back({key.c_str(), value.c_str()});
  char error[kErrorSize] = "";
  device_ = api_.create(&host, c_params.data(), c_params.size(), error, sizeof(error));
  error[kErrorSize - 1] = '\0';
  if (device_ == nullptr) throw Refusal(api_, error);
}

JointDevice::~JointDevice() {
  if (device_ != nullptr) api_.destroy(device_);
}

void JointDevice::SelfCheck() {
  char error[kErrorSize] = "";
  const int status = api_.self_check(device_, error, sizeof(error));
  error[kErrorSize - 1] = '\0';
  if (status != 0) throw DeviceRefused("", std::string("self-check failed: ") + error);
}

bool JointDevice::Ready() { return api_.ready(device_) != 0; }

bool JointDevice::Enable(bool on) { return api_.enable(device_, on ? 1 : 0) == 0; }

std::optional<DeviceSample> JointDevice::Latest() {
  ImpJointSample s{};
  if (api_.latest(device_, &s) == 0) return std::nullopt;
  return ToSample(s);
}

std::optional<DeviceSample> JointDevice::WaitNext(std::uint64_t seen,
                                                  std::chrono::nanoseconds timeout) {
  ImpJointSample s{};
  if (api_.wait_next(device_, seen, static_cast<std::int64_t>(timeout.count()), &s) == 0)
    return std::nullopt;
  return ToSample(s);
}

void JointDevice::Apply(std::uint64_t seq, const Vec2& tau_Nm) {
  const double tau[2] = {tau_Nm[0], tau_Nm[1]};
  api_.write_torque(device_, seq, tau);
}

std::uint64_t JointDevice::TransportMissed() { return api_.transport_missed(device_); }

std::string JointDevice::Describe() {
  char text[256] = "";
  api_.describe(device_, text, sizeof(text));
  text[sizeof(text) - 1] = '\0';
  return text[0] != '\0' ? text : api_.name;
}

std::string DeviceFaultNames(std::uint32_t faults) {
  if (faults == 0) return "none";
  static constexpr std::pair<std::uint32_t, const char*> kNames[] = {
      {IMP_JOINT_FAULT_ESTOP, "e-stop"},
      {IMP_JOINT_FAULT_AMPLIFIER, "amplifier fault"},
      {IMP_JOINT_FAULT_ENCODER, "encoder error"},
      {IMP_JOINT_FAULT_LINK, "link failure"}};
  std::string out;
  std::uint32_t rest = faults;
  for (const auto& [bit, name] : kNames) {
    if ((faults & bit) == 0) continue;
    out += (out.empty() ? "" : ", ") + std::string(name);
    rest &= ~bit;
  }
  if (rest != 0) out += (out.empty() ? "" : ", ") + std::string("unknown bits");
  return out;
}

}  // namespace imp
