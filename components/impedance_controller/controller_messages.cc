#include "impedance_controller/controller_messages.h"

#include "imp/contract/law.h"
#include "imp/contract/topics.h"
#include "wire/convert.h"

namespace imp::wire {

msg::ControllerState ToMessage(const ControllerOutput& out, const Law& law, double t_s) {
  msg::ControllerState m;
  m.t_s = t_s;
  m.xi_m = ToArray(out.error.xi);
  m.xi_dot_m_s = ToArray(out.error.xi_dot);
  m.x_m = ToArray(out.x_m);
  m.x_d_m = ToArray(out.x_d_m);
  m.x_fe_m = ToArray(out.x_fe_m);
  m.f_e_N = ToArray(out.f_e_N);
  m.V = out.V;
  m.V_dot = out.V_dot;
  m.tau_Nm = ToArray(out.tau_Nm);
  m.near_singular = out.near_singular;
  // A law registered outside the IDL's enum is LAW_OTHER; law_name names every law.
  m.law = contract::LawOf(law.name);
  m.law_name = law.name;
  return m;
}

ControllerCycleInput ToControllerCycleInput(const msg::JointState& js, const msg::Wrench& w,
                                            const msg::CartesianSetpoint& sp) {
  ControllerCycleInput in;
  in.joint_seq = js.header.seq;
  in.joint = FromMessage(js);
  in.f_sensor_N = PlanarForce(w);
  in.force_in_range = w.in_range;
  in.setpoint = FromMessage(sp);
  return in;
}

msg::JointCommand ToJointCommand(const Vec2& tau_Nm, const msg::JointState& js,
                                 std::uint64_t stamp_ns, const std::string& source) {
  msg::JointCommand cmd;
  cmd.header = MakeHeader(js.header.seq, stamp_ns, source);
  cmd.answered_seq = js.header.seq;
  cmd.answered_stamp_ns = js.header.stamp_ns;
  cmd.tau_Nm = ToArray(tau_Nm);
  return cmd;
}

msg::ControllerState ToControllerState(const ControllerCycleOutput& out, const Law& law,
                                       const msg::JointState& js, const msg::JointCommand& cmd) {
  msg::ControllerState state = ToMessage(out.state, law, js.t_s);
  state.header = cmd.header;
  state.answered_seq = js.header.seq;
  state.tau_Nm = cmd.tau_Nm;
  state.mode = out.safe_stopped ? msg::Mode::kSafeStop : msg::Mode::kRunning;
  return state;
}

}  // namespace imp::wire
