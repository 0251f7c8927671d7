#pragma once
// Conversions between the core's signal types (imp/signals.h, imp/trajectory.h) and the IDL
// message values that several processes share; a process's own ones live beside it (e.g.
// impedance_controller/controller_messages.h). Neither side knows the other's layout.

#include <array>
#include <cstdint>
#include <string>

#include "imp/contract/messages.h"
#include "imp/signals.h"
#include "imp/trajectory.h"
#include "imp/types.h"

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

msg::PlantJoints ToMessage(const JointReading& r, double t_s);
JointReading FromMessage(const msg::PlantJoints& m);

msg::PlantWrench ToMessage(const Vec6& raw, double t_s);
Vec6 FromMessage(const msg::PlantWrench& m);

}  // namespace imp::wire
