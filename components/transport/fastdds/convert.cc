// Field-by-field copies between value structs and fastddsgen classes. Over-long strings throw
// instead of being truncated silently.

#include "convert.h"

#include "../src/common.h"

namespace imp::transport::fastdds_backend {
namespace {

using detail::CheckLength;

void ToDds(const msg::Header& in, ::imp_msgs::Header& out) {
  CheckLength(in.source, msg::kNameMaxLength, "header.source");
  out.stamp_ns(in.stamp_ns);
  out.seq(in.seq);
  out.source(in.source);
}

void FromDds(const ::imp_msgs::Header& in, msg::Header& out) {
  out.stamp_ns = in.stamp_ns();
  out.seq = in.seq();
  out.source = in.source().to_string();
}

}  // namespace

void ToDds(const msg::JointState& in, ::imp_msgs::JointState& out) {
  ToDds(in.header, out.header());
  out.t_s(in.t_s);
  out.q_rad(in.q_rad);
  out.qd_rad_s(in.qd_rad_s);
  out.tau_applied_Nm(in.tau_applied_Nm);
  out.mode(in.mode);
}

void FromDds(const ::imp_msgs::JointState& in, msg::JointState& out) {
  FromDds(in.header(), out.header);
  out.t_s = in.t_s();
  out.q_rad = in.q_rad();
  out.qd_rad_s = in.qd_rad_s();
  out.tau_applied_Nm = in.tau_applied_Nm();
  out.mode = in.mode();
}

void ToDds(const msg::JointCommand& in, ::imp_msgs::JointCommand& out) {
  ToDds(in.header, out.header());
  out.answered_seq(in.answered_seq);
  out.answered_stamp_ns(in.answered_stamp_ns);
  out.tau_Nm(in.tau_Nm);
}

void FromDds(const ::imp_msgs::JointCommand& in, msg::JointCommand& out) {
  FromDds(in.header(), out.header);
  out.answered_seq = in.answered_seq();
  out.answered_stamp_ns = in.answered_stamp_ns();
  out.tau_Nm = in.tau_Nm();
}

void ToDds(const msg::Wrench& in, ::imp_msgs::Wrench& out) {
  ToDds(in.header, out.header());
  out.force_N(in.force_N);
  out.torque_Nm(in.torque_Nm);
  out.in_range(in.in_range);
}

void FromDds(const ::imp_msgs::Wrench& in, msg::Wrench& out) {
  FromDds(in.header(), out.header);
  out.force_N = in.force_N();
  out.torque_Nm = in.torque_Nm();
  out.in_range = in.in_range();
}

void ToDds(const msg::CartesianSetpoint& in, ::imp_msgs::CartesianSetpoint& out) {
  ToDds(in.header, out.header());
  out.t_s(in.t_s);
  out.x_d_m(in.x_d_m);
  out.xd_d_m_s(in.xd_d_m_s);
  out.xdd_d_m_s2(in.xdd_d_m_s2);
}

void FromDds(const ::imp_msgs::CartesianSetpoint& in, msg::CartesianSetpoint& out) {
  FromDds(in.header(), out.header);
  out.t_s = in.t_s();
  out.x_d_m = in.x_d_m();
  out.xd_d_m_s = in.xd_d_m_s();
  out.xdd_d_m_s2 = in.xdd_d_m_s2();
}

void ToDds(const msg::ControllerState& in, ::imp_msgs::ControllerState& out) {
  ToDds(in.header, out.header());
  out.t_s(in.t_s);
  out.V_dot(in.V_dot);
  out.near_singular(in.near_singular);
  out.answered_seq(in.answered_seq);
  out.xi_m(in.xi_m);
  out.xi_dot_m_s(in.xi_dot_m_s);
  out.x_m(in.x_m);
  out.x_d_m(in.x_d_m);
  out.x_fe_m(in.x_fe_m);
  out.f_e_N(in.f_e_N);
  out.V(in.V);
  out.tau_Nm(in.tau_Nm);
  out.law(in.law);
  out.mode(in.mode);
}

void FromDds(const ::imp_msgs::ControllerState& in, msg::ControllerState& out) {
  FromDds(in.header(), out.header);
  out.t_s = in.t_s();
  out.V_dot = in.V_dot();
  out.near_singular = in.near_singular();
  out.answered_seq = in.answered_seq();
  out.xi_m = in.xi_m();
  out.xi_dot_m_s = in.xi_dot_m_s();
  out.x_m = in.x_m();
  out.x_d_m = in.x_d_m();
  out.x_fe_m = in.x_fe_m();
  out.f_e_N = in.f_e_N();
  out.V = in.V();
  out.tau_Nm = in.tau_Nm();
  out.law = in.law();
  out.mode = in.mode();
}

void ToDds(const msg::ModeCommand& in, ::imp_msgs::ModeCommand& out) {
  ToDds(in.header, out.header());
  CheckLength(in.target, msg::kNameMaxLength, "target");
  out.target(in.target);
  out.command(in.command);
}

void FromDds(const ::imp_msgs::ModeCommand& in, msg::ModeCommand& out) {
  FromDds(in.header(), out.header);
  out.target = in.target().to_string();
  out.command = in.command();
}

void ToDds(const msg::Diagnostics& in, ::imp_msgs::Diagnostics& out) {
  ToDds(in.header, out.header());
  CheckLength(in.component, msg::kNameMaxLength, "component");
  CheckLength(in.reason, msg::kReasonMaxLength, "reason");
  out.component(in.component);
  out.mode(in.mode);
  out.reason(in.reason);
  out.deadline_missed(in.deadline_missed);
  out.liveliness_lost(in.liveliness_lost);
  out.samples_rejected(in.samples_rejected);
  out.overruns(in.overruns);
  out.latency_p50_us(in.latency_p50_us);
  out.latency_p99_us(in.latency_p99_us);
  out.latency_max_us(in.latency_max_us);
  out.torque_rate_limited(in.torque_rate_limited);
}

void FromDds(const ::imp_msgs::Diagnostics& in, msg::Diagnostics& out) {
  FromDds(in.header(), out.header);
  out.component = in.component().to_string();
  out.mode = in.mode();
  out.reason = in.reason().to_string();
  out.deadline_missed = in.deadline_missed();
  out.liveliness_lost = in.liveliness_lost();
  out.samples_rejected = in.samples_rejected();
  out.overruns = in.overruns();
  out.latency_p50_us = in.latency_p50_us();
  out.latency_p99_us = in.latency_p99_us();
  out.latency_max_us = in.latency_max_us();
  out.torque_rate_limited = in.torque_rate_limited();
}

void ToDds(const msg::PlantJoints& in, ::imp_msgs::PlantJoints& out) {
  ToDds(in.header, out.header());
  out.t_s(in.t_s);
  out.q_rad(in.q_rad);
  out.qd_rad_s(in.qd_rad_s);
  out.has_velocity(in.has_velocity);
}

void FromDds(const ::imp_msgs::PlantJoints& in, msg::PlantJoints& out) {
  FromDds(in.header(), out.header);
  out.t_s = in.t_s();
  out.q_rad = in.q_rad();
  out.qd_rad_s = in.qd_rad_s();
  out.has_velocity = in.has_velocity();
}

void ToDds(const msg::PlantWrench& in, ::imp_msgs::PlantWrench& out) {
  ToDds(in.header, out.header());
  out.t_s(in.t_s);
  out.raw(in.raw);
}

void FromDds(const ::imp_msgs::PlantWrench& in, msg::PlantWrench& out) {
  FromDds(in.header(), out.header);
  out.t_s = in.t_s();
  out.raw = in.raw();
}

void ToDds(const msg::ActuatorCommand& in, ::imp_msgs::ActuatorCommand& out) {
  ToDds(in.header, out.header());
  out.answered_seq(in.answered_seq);
  out.tau_Nm(in.tau_Nm);
}

void FromDds(const ::imp_msgs::ActuatorCommand& in, msg::ActuatorCommand& out) {
  FromDds(in.header(), out.header);
  out.answered_seq = in.answered_seq();
  out.tau_Nm = in.tau_Nm();
}

void ToDds(const msg::PlantTruth& in, ::imp_msgs::PlantTruth& out) {
  ToDds(in.header, out.header());
  out.t_s(in.t_s);
  out.q_rad(in.q_rad);
  out.qd_rad_s(in.qd_rad_s);
  out.x_m(in.x_m);
  out.f_e_N(in.f_e_N);
  out.tau_Nm(in.tau_Nm);
}

void FromDds(const ::imp_msgs::PlantTruth& in, msg::PlantTruth& out) {
  FromDds(in.header(), out.header);
  out.t_s = in.t_s();
  out.q_rad = in.q_rad();
  out.qd_rad_s = in.qd_rad_s();
  out.x_m = in.x_m();
  out.f_e_N = in.f_e_N();
  out.tau_Nm = in.tau_Nm();
}

}  // namespace imp::transport::fastdds_backend
