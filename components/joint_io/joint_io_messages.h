#pragma once
// joint_io's own conversions between its cycle's types and the contract's messages (the ones
// shared with other processes are in wire/convert.h).

#include <cstdint>
#include <string>

#include "imp/contract/messages.h"
#include "joint_io/joint_io_cycle.h"
#include "joint_io/safety_monitor.h"

namespace imp::wire {

/// joint_io's JointState for a readout, with sequence number, stamp and mode.
msg::JointState ToJointState(const JointIoReadout& r, std::uint64_t seq, std::uint64_t stamp_ns,
                             const std::string& source);
/// A JointCommand as joint_io's safety monitor sees it; refers to `cmd`'s source.
CommandView ToCommandView(const msg::JointCommand& cmd);

}  // namespace imp::wire
