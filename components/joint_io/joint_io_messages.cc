#include "joint_io/joint_io_messages.h"

#include "imp/contract/topics.h"
#include "wire/convert.h"

namespace imp::wire {

msg::JointState ToJointState(const JointIoReadout& r, std::uint64_t seq, std::uint64_t stamp_ns,
                             const std::string& source) {
  msg::JointState m = ToMessage(r.joint, r.tau_applied_Nm);
  m.header = MakeHeader(seq, stamp_ns, source);
  m.mode = r.safe_stopped ? msg::Mode::kSafeStop : msg::Mode::kRunning;
  return m;
}

CommandView ToCommandView(const msg::JointCommand& cmd) {
  return {cmd.answered_seq, cmd.answered_stamp_ns, ToVec2(cmd.tau_Nm), &cmd.header.source};
}

}  // namespace imp::wire
