// Field-by-field copies between value structs and idlc C structs. Bounded strings are fixed char
// arrays in C; over-long strings throw instead of being truncated.

#include "convert.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "../src/common.h"

namespace imp::transport::cyclone_backend {
namespace {

template <std::size_t N>
void CopyString(const std::string& in, char (&out)[N], const char* field) {
  detail::CheckLength(in, N - 1, field);
  std::memcpy(out, in.c_str(), in.size() + 1);
}

template <std::size_t N>
std::string ReadString(const char (&in)[N]) {
  return std::string(in, strnlen(in, N));
}

template <std::size_t N>
void CopyArray(const std::array<double, N>& in, double (&out)[N]) {
  std::copy(in.begin(), in.end(), out);
}

template <std::size_t N>
std::array<double, N> ReadArray(const double (&in)[N]) {
  std::array<double, N> out{};
  std::copy(in, in + N, out.begin());
  return out;
}

void ToC(const msg::Header& in, ::imp_msgs_Header& out) {
  out.stamp_ns = in.stamp_ns;
  out.seq = in.seq;
  CopyString(in.source, out.source, "header.source");
}

void FromC(const ::imp_msgs_Header& in, msg::Header& out) {
  out.stamp_ns = in.stamp_ns;
  out.seq = in.seq;
  out.source = ReadString(in.source);
}

}  // namespace

void ToC(const msg::JointState& in, ::imp_msgs_JointState& out) {
  ToC(in.header, out.header);
  out.t_s = in.t_s;
  CopyArray(in.q_rad, out.q_rad);
  CopyArray(in.qd_rad_s, out.qd_rad_s);
  CopyArray(in.tau_applied_Nm, out.tau_applied_Nm);
  out.mode = in.mode;
}

void FromC(const ::imp_msgs_JointState& in, msg::JointState& out) {
  FromC(in.header, out.header);
  out.t_s = in.t_s;
  out.q_rad = ReadArray(in.q_rad);
  out.qd_rad_s = ReadArray(in.qd_rad_s);
  out.tau_applied_Nm = ReadArray(in.tau_applied_Nm);
  out.mode = in.mode;
}

void ToC(const msg::JointCommand& in, ::imp_msgs_JointCommand& out) {
  ToC(in.header, out.header);
  out.answered_seq = in.answered_seq;
  out.answered_stamp_ns = in.answered_stamp_ns;
  CopyArray(in.tau_Nm, out.tau_Nm);
}

void FromC(const ::imp_msgs_JointCommand& in, msg::JointCommand& out) {
  FromC(in.header, out.header);
  out.answered_seq = in.answered_seq;
  out.answered_stamp_ns = in.answered_stamp_ns;
  out.tau_Nm = ReadArray(in.tau_Nm);
}

void ToC(const msg::Wrench& in, ::imp_msgs_Wrench& out) {
  ToC(in.header, out.header);
  CopyArray(in.force_N, out.force_N);
  CopyArray(in.torque_Nm, out.torque_Nm);
  out.in_range = in.in_range;
}

void FromC(const ::imp_msgs_Wrench& in, msg::Wrench& out) {
  FromC(in.header, out.header);
  out.force_N = ReadArray(in.force_N);
  out.torque_Nm = ReadArray(in.torque_Nm);
  out.in_range = in.in_range;
}

void ToC(const msg::CartesianSetpoint& in, ::imp_msgs_CartesianSetpoint& out) {
  ToC(in.header, out.header);
  out.t_s = in.t_s;
  CopyArray(in.x_d_m, out.x_d_m);
  CopyArray(in.xd_d_m_s, out.xd_d_m_s);
  CopyArray(in.xdd_d_m_s2, out.xdd_d_m_s2);
}

void FromC(const ::imp_msgs_CartesianSetpoint& in, msg::CartesianSetpoint& out) {
  FromC(in.header, out.header);
  out.t_s = in.t_s;
  out.x_d_m = ReadArray(in.x_d_m);
  out.xd_d_m_s = ReadArray(in.xd_d_m_s);
  out.xdd_d_m_s2 = ReadArray(in.xdd_d_m_s2);
}

void ToC(const msg::ControllerState& in, ::imp_msgs_ControllerState& out) {
  ToC(in.header, out.header);
  out.t_s = in.t_s;
  out.V_dot = in.V_dot;
  out.near_singular = in.near_singular;
  out.answered_seq = in.answered_seq;
  CopyArray(in.xi_m, out.xi_m);
  CopyArray(in.xi_dot_m_s, out.xi_dot_m_s);
  CopyArray(in.x_m, out.x_m);
  CopyArray(in.x_d_m, out.x_d_m);
  CopyArray(in.x_fe_m, out.x_fe_m);
  CopyArray(in.f_e_N, out.f_e_N);
  out.V = in.V;
  CopyArray(in.tau_Nm, out.tau_Nm);
  out.law = in.law;
  out.mode = in.mode;
}

void FromC(const ::imp_msgs_ControllerState& in, msg::ControllerState& out) {
  FromC(in.header, out.header);
  out.t_s = in.t_s;
  out.V_dot = in.V_dot;
  out.near_singular = in.near_singular;
  out.answered_seq = in.answered_seq;
  out.xi_m = ReadArray(in.xi_m);
  out.xi_dot_m_s = ReadArray(in.xi_dot_m_s);
  out.x_m = ReadArray(in.x_m);
  out.x_d_m = ReadArray(in.x_d_m);
  out.x_fe_m = ReadArray(in.x_fe_m);
  out.f_e_N = ReadArray(in.f_e_N);
  out.V = in.V;
  out.tau_Nm = ReadArray(in.tau_Nm);
  out.law = in.law;
  out.mode = in.mode;
}

void ToC(const msg::ModeCommand& in, ::imp_msgs_ModeCommand& out) {
  ToC(in.header, out.header);
  CopyString(in.target, out.target, "target");
  out.command = in.command;
}

void FromC(const ::imp_msgs_ModeCommand& in, msg::ModeCommand& out) {
  FromC(in.header, out.header);
  out.target = ReadString(in.target);
  out.command = in.command;
}

void ToC(const msg::Diagnostics& in, ::imp_msgs_Diagnostics& out) {
  ToC(in.header, out.header);
  CopyString(in.component, out.component, "component");
  out.mode = in.mode;
  CopyString(in.reason, out.reason, "reason");
  out.deadline_missed = in.deadline_missed;
  out.liveliness_lost = in.liveliness_lost;
  out.samples_rejected = in.samples_rejected;
  out.overruns = in.overruns;
  out.latency_p50_us = in.latency_p50_us;
  out.latency_p99_us = in.latency_p99_us;
  out.latency_max_us = in.latency_max_us;
  out.torque_rate_limited = in.torque_rate_limited;
}

void FromC(const ::imp_msgs_Diagnostics& in, msg::Diagnostics& out) {
  FromC(in.header, out.header);
  out.component = ReadString(in.component);
  out.mode = in.mode;
  out.reason = ReadString(in.reason);
  out.deadline_missed = in.deadline_missed;
  out.liveliness_lost = in.liveliness_lost;
  out.samples_rejected = in.samples_rejected;
  out.overruns = in.overruns;
  out.latency_p50_us = in.latency_p50_us;
  out.latency_p99_us = in.latency_p99_us;
  out.latency_max_us = in.latency_max_us;
  out.torque_rate_limited = in.torque_rate_limited;
}

void ToC(const msg::PlantJoints& in, ::imp_msgs_PlantJoints& out) {
  ToC(in.header, out.header);
  out.t_s = in.t_s;
  CopyArray(in.q_rad, out.q_rad);
  CopyArray(in.qd_rad_s, out.qd_rad_s);
  out.has_velocity = in.has_velocity;
}

void FromC(const ::imp_msgs_PlantJoints& in, msg::PlantJoints& out) {
  FromC(in.header, out.header);
  out.t_s = in.t_s;
  out.q_rad = ReadArray(in.q_rad);
  out.qd_rad_s = ReadArray(in.qd_rad_s);
  out.has_velocity = in.has_velocity;
}

void ToC(const msg::PlantWrench& in, ::imp_msgs_PlantWrench& out) {
  ToC(in.header, out.header);
  out.t_s = in.t_s;
  CopyArray(in.raw, out.raw);
}

void FromC(const ::imp_msgs_PlantWrench& in, msg::PlantWrench& out) {
  FromC(in.header, out.header);
  out.t_s = in.t_s;
  out.raw = ReadArray(in.raw);
}

void ToC(const msg::ActuatorCommand& in, ::imp_msgs_ActuatorCommand& out) {
  ToC(in.header, out.header);
  out.answered_seq = in.answered_seq;
  CopyArray(in.tau_Nm, out.tau_Nm);
}

void FromC(const ::imp_msgs_ActuatorCommand& in, msg::ActuatorCommand& out) {
  FromC(in.header, out.header);
  out.answered_seq = in.answered_seq;
  out.tau_Nm = ReadArray(in.tau_Nm);
}

void ToC(const msg::PlantTruth& in, ::imp_msgs_PlantTruth& out) {
  ToC(in.header, out.header);
  out.t_s = in.t_s;
  CopyArray(in.q_rad, out.q_rad);
  CopyArray(in.qd_rad_s, out.qd_rad_s);
  CopyArray(in.x_m, out.x_m);
  CopyArray(in.f_e_N, out.f_e_N);
  CopyArray(in.tau_Nm, out.tau_Nm);
}

void FromC(const ::imp_msgs_PlantTruth& in, msg::PlantTruth& out) {
  FromC(in.header, out.header);
  out.t_s = in.t_s;
  out.q_rad = ReadArray(in.q_rad);
  out.qd_rad_s = ReadArray(in.qd_rad_s);
  out.x_m = ReadArray(in.x_m);
  out.f_e_N = ReadArray(in.f_e_N);
  out.tau_Nm = ReadArray(in.tau_Nm);
}

}  // namespace imp::transport::cyclone_backend
