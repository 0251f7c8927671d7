#include "impedance_controller/controller_messages.h"

#include "wire/convert.h"

namespace imp::wire {

CycleInputs ToCycleInputs(const msg::JointState& js, const msg::Wrench& w,
                          const msg::CartesianSetpoint& sp) {
  const JointSample joint = FromMessage(js);
  const TaskReference reference = FromMessage(sp);
  CycleInputs in;
  in.joint_seq = js.header.seq;
  in.q_rad = joint.q_rad;
  in.qd_rad_s = joint.qd_rad_s;
  in.f_sensor_N = PlanarForce(w);
  in.force_in_range = w.in_range;
  in.x_d_m = reference.x_d_m;
  in.xd_d_m_s = reference.xd_d_m_s;
  in.xdd_d_m_s2 = reference.xdd_d_m_s2;
  return in;
}

msg::ControllerState ToMessage(const ControllerOutput& out, Law law, double t_s) {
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
  m.law = static_cast<std::uint8_t>(law);
  return m;
}

}  // namespace imp::wire
