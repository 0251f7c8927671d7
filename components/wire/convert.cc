#include "wire/convert.h"

#include <cmath>

#include "imp/contract/topics.h"

namespace imp::wire {

msg::Header MakeHeader(std::uint64_t seq, std::uint64_t stamp_ns, const std::string& source) {
  msg::Header h;
  h.seq = seq;
  h.stamp_ns = stamp_ns;
  h.source = source;
  return h;
}

std::uint64_t SimStampNs(std::uint64_t k, double h_s) {
  return static_cast<std::uint64_t>(std::llround(static_cast<double>(k) * h_s * 1e9));
}

msg::JointState ToMessage(const JointSample& s, const Vec2& tau_applied_Nm) {
  msg::JointState m;
  m.t_s = s.t_s;
  m.q_rad = ToArray(s.q_rad);
  m.qd_rad_s = ToArray(s.qd_rad_s);
  m.tau_applied_Nm = ToArray(tau_applied_Nm);
  return m;
}

JointSample FromMessage(const msg::JointState& m) {
  JointSample s;
  s.t_s = m.t_s;
  s.q_rad = ToVec2(m.q_rad);
  s.qd_rad_s = ToVec2(m.qd_rad_s);
  return s;
}

msg::Wrench ToMessage(const WrenchSample& s) {
  msg::Wrench m;
  for (int i = 0; i < 3; ++i) {
    m.force_N[i] = s.wrench(i);
    m.torque_Nm[i] = s.wrench(3 + i);
  }
  m.in_range = s.in_range;
  return m;
}

Vec2 PlanarForce(const msg::Wrench& m) { return {m.force_N[0], m.force_N[1]}; }

msg::CartesianSetpoint ToMessage(const TaskReference& r) {
  msg::CartesianSetpoint m;
  m.t_s = r.t_s;
  m.x_d_m = ToArray(r.x_d_m);
  m.xd_d_m_s = ToArray(r.xd_d_m_s);
  m.xdd_d_m_s2 = ToArray(r.xdd_d_m_s2);
  return m;
}

TaskReference FromMessage(const msg::CartesianSetpoint& m) {
  TaskReference r;
  r.t_s = m.t_s;
  r.x_d_m = ToVec2(m.x_d_m);
  r.xd_d_m_s = ToVec2(m.xd_d_m_s);
  r.xdd_d_m_s2 = ToVec2(m.xdd_d_m_s2);
  return r;
}

msg::PlantJoints ToMessage(const JointReading& r, double t_s) {
  msg::PlantJoints m;
  m.t_s = t_s;
  m.q_rad = ToArray(r.q_rad);
  m.has_velocity = r.qd_rad_s.has_value();
  if (r.qd_rad_s) m.qd_rad_s = ToArray(*r.qd_rad_s);
  return m;
}

JointReading FromMessage(const msg::PlantJoints& m) {
  JointReading r;
  r.q_rad = ToVec2(m.q_rad);
  if (m.has_velocity) r.qd_rad_s = ToVec2(m.qd_rad_s);
  return r;
}

msg::PlantWrench ToMessage(const Vec6& raw, double t_s) {
  msg::PlantWrench m;
  m.t_s = t_s;
  for (int i = 0; i < 6; ++i) m.raw[i] = raw(i);
  return m;
}

Vec6 FromMessage(const msg::PlantWrench& m) {
  Vec6 v;
  for (int i = 0; i < 6; ++i) v(i) = m.raw[i];
  return v;
}

}  // namespace imp::wire
