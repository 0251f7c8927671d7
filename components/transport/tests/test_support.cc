// Sample factories with awkward values (sub-normals, negative zero, large magnitudes, strings at
// their IDL bound) and bit-exact comparisons.

#include "test_support.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace imp::transport::testing {
namespace {

std::uint64_t Bits(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

/// A double that exercises every byte: varies with i and field, includes -0 and sub-normals.
double Value(int i, int field) {
  switch ((i + field) % 5) {
    case 0:
      return -0.0;
    case 1:
      return std::numeric_limits<double>::denorm_min() * (i + 1);
    case 2:
      return -1.0e300 / (field + 1);
    default:
      return std::nextafter(0.1 * i + field, 1.0e9);
  }
}

template <std::size_t N>
std::array<double, N> Values(int i, int field) {
  std::array<double, N> out{};
  for (std::size_t k = 0; k < N; ++k) out[k] = Value(i, field * 10 + static_cast<int>(k));
  return out;
}

template <std::size_t N>
void ExpectBits(const std::array<double, N>& a, const std::array<double, N>& b, const char* what) {
  for (std::size_t k = 0; k < N; ++k) EXPECT_EQ(Bits(a[k]), Bits(b[k])) << what << "[" << k << "]";
}

void ExpectBits(double a, double b, const char* what) { EXPECT_EQ(Bits(a), Bits(b)) << what; }

void ExpectSame(const msg::Header& a, const msg::Header& b) {
  EXPECT_EQ(a.stamp_ns, b.stamp_ns);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.source, b.source);
}

}  // namespace

std::string FilledString(std::size_t length, int seed) {
  std::string out(length, 'a');
  for (std::size_t k = 0; k < length; ++k) out[k] = static_cast<char>('!' + (seed + k * 7) % 94);
  return out;
}

msg::Header MakeHeader(int i) {
  // Full 64-bit range, and a source whose length cycles from 0 to the bound of 32.
  return msg::Header{0xF00DBABE00000000ULL + static_cast<std::uint64_t>(i) * 2500000ULL,
                     std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(i),
                     FilledString(static_cast<std::size_t>(i) % (msg::kNameMaxLength + 1), i)};
}

msg::JointState MakeJointState(int i) {
  msg::JointState s;
  s.header = MakeHeader(i);
  s.q_rad = Values<2>(i, 1);
  s.qd_rad_s = Values<2>(i, 2);
  s.tau_applied_Nm = Values<2>(i, 3);
  s.mode = 0xA5A50000u + static_cast<std::uint32_t>(i);
  return s;
}

msg::JointCommand MakeJointCommand(int i) {
  msg::JointCommand s;
  s.header = MakeHeader(i);
  s.answered_seq = 1000u + static_cast<std::uint64_t>(i);
  s.answered_stamp_ns = 0x0123456789ABCDEFULL;
  s.tau_Nm = Values<2>(i, 4);
  return s;
}

msg::Wrench MakeWrench(int i) {
  msg::Wrench s;
  s.header = MakeHeader(i);
  s.force_N = Values<3>(i, 5);
  s.torque_Nm = Values<3>(i, 6);
  s.in_range = (i % 2) == 1;
  return s;
}

msg::CartesianSetpoint MakeCartesianSetpoint(int i) {
  msg::CartesianSetpoint s;
  s.header = MakeHeader(i);
  s.t_s = Value(i, 7);
  s.x_d_m = Values<2>(i, 8);
  s.xd_d_m_s = Values<2>(i, 9);
  s.xdd_d_m_s2 = Values<2>(i, 10);
  return s;
}

msg::ControllerState MakeControllerState(int i) {
  msg::ControllerState s;
  s.header = MakeHeader(i);
  s.answered_seq = 77u + static_cast<std::uint64_t>(i);
  s.xi_m = Values<2>(i, 11);
  s.xi_dot_m_s = Values<2>(i, 12);
  s.x_m = Values<2>(i, 13);
  s.x_d_m = Values<2>(i, 14);
  s.x_fe_m = Values<2>(i, 15);
  s.f_e_N = Values<2>(i, 16);
  s.V = Value(i, 17);
  s.tau_Nm = Values<2>(i, 18);
  s.law = 2;
  s.mode = 0xFE;
  return s;
}

msg::ModeCommand MakeModeCommand(int i) {
  msg::ModeCommand s;
  s.header = MakeHeader(i);
  s.target = FilledString(msg::kNameMaxLength, i + 3);
  s.command = 0x81;
  return s;
}

msg::Diagnostics MakeDiagnostics(int i) {
  msg::Diagnostics s;
  s.header = MakeHeader(i);
  s.component = FilledString(msg::kNameMaxLength - 1, i + 5);
  s.mode = 4;
  s.reason = FilledString(msg::kReasonMaxLength, i + 9);
  s.deadline_missed = 1;
  s.liveliness_lost = 2;
  s.samples_rejected = 3;
  s.overruns = std::numeric_limits<std::uint64_t>::max();
  s.latency_p50_us = Value(i, 19);
  s.latency_p99_us = Value(i, 20);
  s.latency_max_us = Value(i, 21);
  s.torque_rate_limited = 7;
  return s;
}

void ExpectSame(const msg::JointState& a, const msg::JointState& b) {
  ExpectSame(a.header, b.header);
  ExpectBits(a.q_rad, b.q_rad, "q_rad");
  ExpectBits(a.qd_rad_s, b.qd_rad_s, "qd_rad_s");
  ExpectBits(a.tau_applied_Nm, b.tau_applied_Nm, "tau_applied_Nm");
  EXPECT_EQ(a.mode, b.mode);
}

void ExpectSame(const msg::JointCommand& a, const msg::JointCommand& b) {
  ExpectSame(a.header, b.header);
  EXPECT_EQ(a.answered_seq, b.answered_seq);
  EXPECT_EQ(a.answered_stamp_ns, b.answered_stamp_ns);
  ExpectBits(a.tau_Nm, b.tau_Nm, "tau_Nm");
}

void ExpectSame(const msg::Wrench& a, const msg::Wrench& b) {
  ExpectSame(a.header, b.header);
  ExpectBits(a.force_N, b.force_N, "force_N");
  ExpectBits(a.torque_Nm, b.torque_Nm, "torque_Nm");
  EXPECT_EQ(a.in_range, b.in_range);
}

void ExpectSame(const msg::CartesianSetpoint& a, const msg::CartesianSetpoint& b) {
  ExpectSame(a.header, b.header);
  ExpectBits(a.t_s, b.t_s, "t_s");
  ExpectBits(a.x_d_m, b.x_d_m, "x_d_m");
  ExpectBits(a.xd_d_m_s, b.xd_d_m_s, "xd_d_m_s");
  ExpectBits(a.xdd_d_m_s2, b.xdd_d_m_s2, "xdd_d_m_s2");
}

void ExpectSame(const msg::ControllerState& a, const msg::ControllerState& b) {
  ExpectSame(a.header, b.header);
  EXPECT_EQ(a.answered_seq, b.answered_seq);
  ExpectBits(a.xi_m, b.xi_m, "xi_m");
  ExpectBits(a.xi_dot_m_s, b.xi_dot_m_s, "xi_dot_m_s");
  ExpectBits(a.x_m, b.x_m, "x_m");
  ExpectBits(a.x_d_m, b.x_d_m, "x_d_m");
  ExpectBits(a.x_fe_m, b.x_fe_m, "x_fe_m");
  ExpectBits(a.f_e_N, b.f_e_N, "f_e_N");
  ExpectBits(a.V, b.V, "V");
  ExpectBits(a.tau_Nm, b.tau_Nm, "tau_Nm");
  EXPECT_EQ(a.law, b.law);
  EXPECT_EQ(a.mode, b.mode);
}

void ExpectSame(const msg::ModeCommand& a, const msg::ModeCommand& b) {
  ExpectSame(a.header, b.header);
  EXPECT_EQ(a.target, b.target);
  EXPECT_EQ(a.command, b.command);
}

void ExpectSame(const msg::Diagnostics& a, const msg::Diagnostics& b) {
  ExpectSame(a.header, b.header);
  EXPECT_EQ(a.component, b.component);
  EXPECT_EQ(a.mode, b.mode);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.deadline_missed, b.deadline_missed);
  EXPECT_EQ(a.liveliness_lost, b.liveliness_lost);
  EXPECT_EQ(a.samples_rejected, b.samples_rejected);
  EXPECT_EQ(a.overruns, b.overruns);
  ExpectBits(a.latency_p50_us, b.latency_p50_us, "latency_p50_us");
  ExpectBits(a.latency_p99_us, b.latency_p99_us, "latency_p99_us");
  ExpectBits(a.latency_max_us, b.latency_max_us, "latency_max_us");
  EXPECT_EQ(a.torque_rate_limited, b.torque_rate_limited);
}

}  // namespace imp::transport::testing
