#pragma once
// The controller's own conversions between its step types and the contract's messages (the
// ones shared with other processes are in wire/convert.h).

#include "imp/contract/messages.h"
#include "imp/impedance_law.h"
#include "impedance_controller/controller_cycle.h"
#include "impedance_controller/impedance_controller.h"
#include "impedance_controller/input_guard.h"

namespace imp::wire {

msg::ControllerState ToMessage(const ControllerOutput& out, const Law& law, double t_s);

/// The controller cycle's inputs for one JointState with the newest Wrench and
/// CartesianSetpoint; arrival ages (wall) and the re-arm request are left for the caller.
ControllerCycleInput ToControllerCycleInput(const msg::JointState& js, const msg::Wrench& w,
                                            const msg::CartesianSetpoint& sp);
/// The JointCommand answering `js` with `tau_Nm`, stamped `stamp_ns` by `source`.
msg::JointCommand ToJointCommand(const Vec2& tau_Nm, const msg::JointState& js,
                                 std::uint64_t stamp_ns, const std::string& source);
/// The ControllerState of an answered cycle: header and torque as in its JointCommand `cmd`.
msg::ControllerState ToControllerState(const ControllerCycleOutput& out, const Law& law,
                                       const msg::JointState& js, const msg::JointCommand& cmd);

}  // namespace imp::wire
