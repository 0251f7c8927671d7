#pragma once
// The controller's own conversions between its step types and the contract's messages (the
// ones shared with other processes are in wire/convert.h).

#include "imp/contract/messages.h"
#include "imp/impedance_law.h"
#include "impedance_controller/impedance_controller.h"
#include "impedance_controller/input_guard.h"

namespace imp::wire {

msg::ControllerState ToMessage(const ControllerOutput& out, Law law, double t_s);

/// What the controller's input checks judge for one JointState with the newest Wrench and
/// CartesianSetpoint; the arrival ages are left at 0 (lockstep) for the caller to set in wall mode.
CycleInputs ToCycleInputs(const msg::JointState& js, const msg::Wrench& w,
                          const msg::CartesianSetpoint& sp);

}  // namespace imp::wire
