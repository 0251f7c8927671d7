// Small joint device plug-ins for joint_device_test and joint_device_system_test, one per
// variant (IMP_TEST_DEVICE_VARIANT): a good one, and one for each way a plug-in is refused.
//   good             a synthetic arm at rest: samples on demand, param `gain` (> 0)
//   other_version    imp_joint_device_abi_version() returns the next version
//   no_api_symbol    exports no imp_joint_device_api
//   missing_function its table has no write_torque
//   failing_check    its self-check fails ("amplifier 2 does not answer")

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "joint_io/joint_device_abi.h"

#define IMP_GOOD 0
#define IMP_OTHER_VERSION 1
#define IMP_NO_API_SYMBOL 2
#define IMP_MISSING_FUNCTION 3
#define IMP_FAILING_CHECK 4

struct ImpJointDevice {
  double gain = 1.0;
  std::uint64_t seq = 0;
};

namespace {

ImpJointDevice* Create(const ImpJointDeviceHost*, const ImpJointDeviceParam* params,
                       std::size_t count, char* error, std::size_t error_size) {
  auto* d = new ImpJointDevice;
  for (std::size_t i = 0; i < count; ++i) {
    if (std::strcmp(params[i].key, "gain") == 0) d->gain = std::atof(params[i].value);
  }
  if (!(d->gain > 0)) {
    std::snprintf(error, error_size, "gain: must be positive");
    delete d;
    return nullptr;
  }
  return d;
}
void Destroy(ImpJointDevice* d) { delete d; }
int SelfCheck(ImpJointDevice*, char* error, std::size_t size) {
  if (IMP_TEST_DEVICE_VARIANT == IMP_FAILING_CHECK) {
    std::snprintf(error, size, "amplifier 2 does not answer");
    return 1;
  }
  return 0;
}
int Ready(ImpJointDevice*) { return 1; }
int Enable(ImpJointDevice*, int) { return 0; }
int Sample(ImpJointDevice* d, ImpJointSample* out) {
  out->seq = ++d->seq;
  out->t_s = static_cast<double>(d->seq) * 0.0025;
  out->q_rad[0] = out->q_rad[1] = 0.0;
  out->flags = IMP_JOINT_SAMPLE_VALID;
  out->faults = 0;
  out->received = d->seq;
  return 1;
}
int WaitNext(ImpJointDevice* d, std::uint64_t, std::int64_t, ImpJointSample* out) {
  return Sample(d, out);
}
void WriteTorque(ImpJointDevice*, std::uint64_t, const double*) {}
std::uint64_t TransportMissed(ImpJointDevice*) { return 0; }
void Describe(ImpJointDevice*, char* text, std::size_t size) {
  std::snprintf(text, size, "test device");
}

constexpr const char* kParams[] = {"gain", nullptr};

const ImpJointDeviceApi kApi = {
    IMP_JOINT_DEVICE_ABI_VERSION,
    sizeof(ImpJointDeviceApi),
    "test_device",
    kParams,
    Create,
    Destroy,
    SelfCheck,
    Ready,
    Enable,
    Sample,
    WaitNext,
    IMP_TEST_DEVICE_VARIANT == IMP_MISSING_FUNCTION ? nullptr : WriteTorque,
    TransportMissed,
    Describe};

}  // namespace

extern "C" {
__attribute__((visibility("default"))) std::uint32_t imp_joint_device_abi_version(void) {
  return IMP_TEST_DEVICE_VARIANT == IMP_OTHER_VERSION ? IMP_JOINT_DEVICE_ABI_VERSION + 1
                                                      : IMP_JOINT_DEVICE_ABI_VERSION;
}
#if IMP_TEST_DEVICE_VARIANT != IMP_NO_API_SYMBOL
__attribute__((visibility("default"))) const ImpJointDeviceApi* imp_joint_device_api(void) {
  return &kApi;
}
#endif
}
