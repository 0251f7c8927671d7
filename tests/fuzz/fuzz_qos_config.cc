// libFuzzer harness: the QoS file loader (runtime/qos_profile.h) for both clock modes.
//
// Invariants: a refused file throws imp::Error with "file:line:col: " (never another exception);
// an accepted one has every history in [0, 10000] and every deadline and lease in (0, 1 day],
// which both DDS vendors accept.

#include <chrono>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "imp/contract/qos_profile.h"
#include "imp/error.h"

namespace {

using namespace imp;

void CheckTopic(const contract::TopicQos& q, const char* which) {
  const auto in_range = [](const std::optional<std::chrono::nanoseconds>& d) {
    return !d || (d->count() > 0 && *d <= std::chrono::hours(24));
  };
  fuzz::Check(q.history_depth >= 0 && q.history_depth <= 10000,
              std::string(which) + ": history out of range");
  fuzz::Check(in_range(q.deadline), std::string(which) + ": deadline out of range");
  fuzz::Check(in_range(q.liveliness_lease), std::string(which) + ": lease out of range");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::WriteTempFile(data, size, "_qos.yaml");
  // One clock and one h per input (chosen by its length): h at both ends of its range.
  const contract::ClockMode mode =
      size % 2 ? contract::ClockMode::kWall : contract::ClockMode::kLockstep;
  const double h_values[] = {1e-5, 0.0025, 0.1};
  const double h_s = h_values[(size / 2) % 3];
  try {
    const contract::QosProfile p = contract::LoadQosProfile(path, mode, h_s);
    CheckTopic(p.periodic, "periodic");
    CheckTopic(p.periodic_ahead, "periodic_ahead");
    CheckTopic(p.state, "state");
    CheckTopic(p.diagnostics, "diagnostics");
    CheckTopic(p.command, "command");
  } catch (const Error& e) {
    fuzz::Check(fuzz::IsLocatedConfigError(e.what()),
                std::string("error without file:line:col: ") + e.what());
  }
  return 0;
}
