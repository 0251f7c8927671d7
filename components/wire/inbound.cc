#include "wire/inbound.h"

#include <cmath>
#include <cstdlib>

#include "imp/contract/topics.h"

namespace imp::wire {
namespace {

template <size_t N>
bool Finite(const std::array<double, N>& a) {
  for (double v : a) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// Beyond it an encoder value is corrupt: no joint turns 10^6 rad, or at 10^6 rad/s (and the
// backward difference of two such values over h stays finite).
constexpr double kMaxJointValue = 1e6;

template <size_t N>
bool Bounded(const std::array<double, N>& a, double bound) {
  for (double v : a) {
    if (!(std::abs(v) <= bound)) return false;  // also false for NaN
  }
  return true;
}

}  // namespace

bool ValidPlantJoints(const msg::PlantJoints& m) {
  return std::isfinite(m.t_s) && Bounded(m.q_rad, kMaxJointValue) &&
         (!m.has_velocity || Bounded(m.qd_rad_s, kMaxJointValue));
}

bool ValidActuatorCommand(const msg::ActuatorCommand& m) { return Finite(m.tau_Nm); }

bool ValidDiagnostics(const msg::Diagnostics& d) {
  if (d.component.empty() || d.component.size() > 32) return false;
  for (char ch : d.component) {
    if (!((ch >= 'a' && ch <= 'z') || ch == '_')) return false;
  }
  if (!msg::IsValid(d.mode)) return false;
  if (d.reason.size() > msg::Diagnostics::kReasonMaxLength) return false;
  for (double v : {d.latency_p50_us, d.latency_p99_us, d.latency_max_us}) {
    if (!std::isfinite(v) || v < 0) return false;
  }
  return true;
}

ModeRequest ClassifyModeCommand(const msg::ModeCommand& c, const std::string& self) {
  if (c.target != self && c.target != "*") return ModeRequest::kNone;
  if (c.command == msg::Command::kRun) return ModeRequest::kRun;
  if (c.command == msg::Command::kStop) return ModeRequest::kStop;
  return ModeRequest::kNone;
}

std::optional<double> SafeStopTime(const std::string& reason) {
  static const std::string kTag = "safe stop at t=";
  if (reason.rfind(kTag, 0) != 0) return std::nullopt;
  const char* begin = reason.c_str() + kTag.size();
  char* end = nullptr;
  const double t = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(t)) return std::nullopt;
  return t;
}

}  // namespace imp::wire
