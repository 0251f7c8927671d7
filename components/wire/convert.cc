#include "wire/convert.h"

#include <cmath>

#include "wire/topics.h"

namespace imp::wire {

transport::Header MakeHeader(std::uint64_t seq, std::uint64_t stamp_ns, const std::string& source) {
  transport::Header h;
  h.seq = seq;
  h.stamp_ns = stamp_ns;
  h.source = source;
  return h;
}

std::uint64_t SimStampNs(std::uint64_t k, double h_s) {
  return static_cast<std::uint64_t>(std::llround(static_cast<double>(k) * h_s * 1e9));
}

transport::JointState ToMessage(const JointSample& s, const Vec2& tau_applied_Nm) {
  transport::JointState m;
  m.t_s = s.t_s;
  m.q_rad = ToArray(s.q_rad);
  m.qd_rad_s = ToArray(s.qd_rad_s);
  m.tau_applied_Nm = ToArray(tau_applied_Nm);
  return m;
}

JointSample FromMessage(const transport::JointState& m) {
  JointSample s;
  s.t_s = m.t_s;
  s.q_rad = ToVec2(m.q_rad);
  s.qd_rad_s = ToVec2(m.qd_rad_s);
  return s;
}

transport::Wrench ToMessage(const WrenchSample& s) {
  transport::Wrench m;
  for (int i = 0; i < 3; ++i) {
    m.force_N[i] = s.wrench(i);
    m.torque_Nm[i] = s.wrench(3 + i);
  }
  m.in_range = s.in_range;
  return m;
}

Vec2 PlanarForce(const transport::Wrench& m) { return {m.force_N[0], m.force_N[1]}; }

transport::CartesianSetpoint ToMessage(const TaskReference& r) {
  transport::CartesianSetpoint m;
  m.t_s = r.t_s;
  m.x_d_m = ToArray(r.x_d_m);
  m.xd_d_m_s = ToArray(r.xd_d_m_s);
  m.xdd_d_m_s2 = ToArray(r.xdd_d_m_s2);
  return m;
}

TaskReference FromMessage(const transport::CartesianSetpoint& m) {
  TaskReference r;
  r.t_s = m.t_s;
  r.x_d_m = ToVec2(m.x_d_m);
  r.xd_d_m_s = ToVec2(m.xd_d_m_s);
  r.xdd_d_m_s2 = ToVec2(m.xdd_d_m_s2);
  return r;
}

ControllerCycleInput ToControllerCycleInput(const transport::JointState& js,
                                            const transport::Wrench& w,
                                            const transport::CartesianSetpoint& sp) {
  ControllerCycleInput in;
  in.joint_seq = js.header.seq;
  in.joint = FromMessage(js);
  in.f_sensor_N = PlanarForce(w);
  in.force_in_range = w.in_range;
  in.setpoint = FromMessage(sp);
  return in;
}

transport::JointCommand ToJointCommand(const Vec2& tau_Nm, const transport::JointState& js,
                                       std::uint64_t stamp_ns, const std::string& source) {
  transport::JointCommand cmd;
  cmd.header = MakeHeader(js.header.seq, stamp_ns, source);
  cmd.answered_seq = js.header.seq;
  cmd.answered_stamp_ns = js.header.stamp_ns;
  cmd.tau_Nm = ToArray(tau_Nm);
  return cmd;
}

transport::ControllerState ToControllerState(const ControllerCycleOutput& out, Law law,
                                             const transport::JointState& js,
                                             const transport::JointCommand& cmd) {
  transport::ControllerState state = ToMessage(out.state, law, js.t_s);
  state.header = cmd.header;
  state.answered_seq = js.header.seq;
  state.tau_Nm = cmd.tau_Nm;
  state.mode =
      static_cast<std::uint8_t>(out.safe_stopped ? wire::Mode::kSafeStop : wire::Mode::kRunning);
  return state;
}

transport::ControllerState ToMessage(const ControllerOutput& out, Law law, double t_s) {
  transport::ControllerState m;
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

transport::JointState ToJointState(const JointIoReadout& r, std::uint64_t seq,
                                   std::uint64_t stamp_ns, const std::string& source) {
  transport::JointState m = ToMessage(r.joint, r.tau_applied_Nm);
  m.header = MakeHeader(seq, stamp_ns, source);
  m.mode =
      static_cast<std::uint32_t>(r.safe_stopped ? wire::Mode::kSafeStop : wire::Mode::kRunning);
  return m;
}

CommandView ToCommandView(const transport::JointCommand& cmd) {
  return {cmd.answered_seq, cmd.answered_stamp_ns, ToVec2(cmd.tau_Nm), &cmd.header.source};
}

transport::PlantJoints ToMessage(const JointReading& r, double t_s) {
  transport::PlantJoints m;
  m.t_s = t_s;
  m.q_rad = ToArray(r.q_rad);
  m.has_velocity = r.qd_rad_s.has_value();
  if (r.qd_rad_s) m.qd_rad_s = ToArray(*r.qd_rad_s);
  return m;
}

JointReading FromMessage(const transport::PlantJoints& m) {
  JointReading r;
  r.q_rad = ToVec2(m.q_rad);
  if (m.has_velocity) r.qd_rad_s = ToVec2(m.qd_rad_s);
  return r;
}

transport::PlantWrench ToMessage(const Vec6& raw, double t_s) {
  transport::PlantWrench m;
  m.t_s = t_s;
  for (int i = 0; i < 6; ++i) m.raw[i] = raw(i);
  return m;
}

Vec6 FromMessage(const transport::PlantWrench& m) {
  Vec6 v;
  for (int i = 0; i < 6; ++i) v(i) = m.raw[i];
  return v;
}

}  // namespace imp::wire

namespace imp::wire {

const char* ModeName(Mode mode) {
  switch (mode) {
    case Mode::kStarting:
      return "starting";
    case Mode::kReady:
      return "ready";
    case Mode::kRunning:
      return "running";
    case Mode::kSafeStop:
      return "safe-stop";
    case Mode::kFault:
      return "fault";
  }
  return "?";
}

}  // namespace imp::wire
