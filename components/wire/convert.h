#pragma once
// Conversions between the step functions' value types and the IDL message values. The only
// place where the two meet, so neither side knows the other's layout.

#include <array>
#include <cstdint>
#include <string>

#include "force_sensor/force_sensor.h"
#include "imp/transport/messages.h"
#include "impedance_controller/controller_cycle.h"
#include "impedance_controller/impedance_controller.h"
#include "impedance_controller/input_guard.h"
#include "joint_io/joint_io.h"
#include "joint_io/joint_io_cycle.h"

namespace imp::wire {

inline std::array<double, 2> ToArray(const Vec2& v) { return {v(0), v(1)}; }
inline Vec2 ToVec2(const std::array<double, 2>& a) { return {a[0], a[1]}; }

/// Header with `seq`, `stamp_ns` and the writer's name.
transport::Header MakeHeader(std::uint64_t seq, std::uint64_t stamp_ns, const std::string& source);

/// Simulated time t = k·h in nanoseconds, as lockstep stamps carry it.
std::uint64_t SimStampNs(std::uint64_t k, double h_s);

transport::JointState ToMessage(const JointSample& s, const Vec2& tau_applied_Nm);
JointSample FromMessage(const transport::JointState& m);

transport::Wrench ToMessage(const WrenchSample& s);
Vec2 PlanarForce(const transport::Wrench& m);

transport::CartesianSetpoint ToMessage(const TaskReference& r);
TaskReference FromMessage(const transport::CartesianSetpoint& m);

transport::ControllerState ToMessage(const ControllerOutput& out, Law law, double t_s);

/// The controller cycle's inputs for one JointState with the newest Wrench and
/// CartesianSetpoint; arrival ages (wall) and the re-arm request are left for the caller.
ControllerCycleInput ToControllerCycleInput(const transport::JointState& js,
                                            const transport::Wrench& w,
                                            const transport::CartesianSetpoint& sp);
/// The JointCommand answering `js` with `tau_Nm`, stamped `stamp_ns` by `source`.
transport::JointCommand ToJointCommand(const Vec2& tau_Nm, const transport::JointState& js,
                                       std::uint64_t stamp_ns, const std::string& source);
/// The ControllerState of an answered cycle: header and torque as in its JointCommand `cmd`.
transport::ControllerState ToControllerState(const ControllerCycleOutput& out, Law law,
                                             const transport::JointState& js,
                                             const transport::JointCommand& cmd);

/// joint_io's JointState for a readout, with sequence number, stamp and mode.
transport::JointState ToJointState(const JointIoReadout& r, std::uint64_t seq,
                                   std::uint64_t stamp_ns, const std::string& source);
/// A JointCommand as joint_io's safety monitor sees it; refers to `cmd`'s source.
CommandView ToCommandView(const transport::JointCommand& cmd);

transport::PlantJoints ToMessage(const JointReading& r, double t_s);
JointReading FromMessage(const transport::PlantJoints& m);

transport::PlantWrench ToMessage(const Vec6& raw, double t_s);
Vec6 FromMessage(const transport::PlantWrench& m);

}  // namespace imp::wire
