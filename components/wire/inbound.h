#pragma once
// Checks on incoming messages that have no step library of their own to check them (DESIGN §7):
// the simulated hardware's raw I/O, ModeCommand and Diagnostics. JointCommand is checked by
// joint_io's SafetyMonitor, JointState, Wrench and CartesianSetpoint by the controller's
// InputGuard, PlantWrench by the ForceSensorProcessor. A sample that fails is counted and
// never used.

#include <optional>
#include <string>

#include "imp/contract/messages.h"

namespace imp::wire {

/// PlantJoints as joint_io's encoder device takes it: finite t; q, and q̇ if the device has one,
/// within ±10^6 rad (rad/s) — beyond that a reading is corrupt.
bool ValidPlantJoints(const msg::PlantJoints& m);

/// ActuatorCommand as the plant's amplifiers take it: finite torques (saturation is theirs).
bool ValidActuatorCommand(const msg::ActuatorCommand& m);

/// Diagnostics as imp_run and imp_rogue take them: a component name of [a-z_] (1..32), a mode
/// of msg::Mode, a reason of at most 128 bytes (any text: the JSON writers escape it), finite
/// non-negative latencies.
bool ValidDiagnostics(const msg::Diagnostics& d);

/// What a ModeCommand asks of the component named `self`.
enum class ModeRequest { kNone, kRun, kStop };
/// kRun/kStop only for a command addressed to `self` or "*" with a known command value.
ModeRequest ClassifyModeCommand(const msg::ModeCommand& c, const std::string& self);

/// The t [s] of a reason "safe stop at t=<t> s ...", if the reason is one and t is finite.
std::optional<double> SafeStopTime(const std::string& reason);

}  // namespace imp::wire
