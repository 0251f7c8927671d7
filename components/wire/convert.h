#pragma once
// Conversions between the step functions' value types and the IDL message values. The only
// place where the two meet, so neither side knows the other's layout.

#include <array>
#include <cstdint>
#include <string>

#include "force_sensor/force_sensor.h"
#include "imp/contract/messages.h"
#include "impedance_controller/impedance_controller.h"
#include "impedance_controller/input_guard.h"
#include "joint_io/joint_io.h"

namespace imp::wire {

inline std::array<double, 2> ToArray(const Vec2& v) { return {v(0), v(1)}; }
inline Vec2 ToVec2(const std::array<double, 2>& a) { return {a[0], a[1]}; }

/// Header with `seq`, `stamp_ns` and the writer's name.
msg::Header MakeHeader(std::uint64_t seq, std::uint64_t stamp_ns, const std::string& source);

/// Simulated time t = k·h in nanoseconds, as lockstep stamps carry it.
std::uint64_t SimStampNs(std::uint64_t k, double h_s);

msg::JointState ToMessage(const JointSample& s, const Vec2& tau_applied_Nm);
JointSample FromMessage(const msg::JointState& m);

msg::Wrench ToMessage(const WrenchSample& s);
Vec2 PlanarForce(const msg::Wrench& m);

msg::CartesianSetpoint ToMessage(const TaskReference& r);
TaskReference FromMessage(const msg::CartesianSetpoint& m);

msg::ControllerState ToMessage(const ControllerOutput& out, Law law, double t_s);

/// What the controller's input checks judge for one JointState with the newest Wrench and
/// CartesianSetpoint; the arrival ages are left at 0 (lockstep) for the caller to set in wall mode.
CycleInputs ToCycleInputs(const msg::JointState& js, const msg::Wrench& w,
                          const msg::CartesianSetpoint& sp);

msg::PlantJoints ToMessage(const JointReading& r, double t_s);
JointReading FromMessage(const msg::PlantJoints& m);

msg::PlantWrench ToMessage(const Vec6& raw, double t_s);
Vec6 FromMessage(const msg::PlantWrench& m);

}  // namespace imp::wire
