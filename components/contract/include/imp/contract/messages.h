#pragma once

// Plain C++ value types mirroring idl/impedance.idl. The rest of the code base only ever sees
// these; each DDS backend converts them to and from its generated types.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace imp::msg {

/// Upper bounds (characters, without terminator) of the bounded IDL strings.
inline constexpr std::size_t kNameMaxLength = 32;     ///< string<32>
inline constexpr std::size_t kReasonMaxLength = 128;  ///< string<128>

/// Common header: publisher-clock stamp, per-writer sequence number and source name (<= 32 chars).
struct Header {
  std::uint64_t stamp_ns = 0;
  std::uint64_t seq = 0;
  std::string source;
};

/// Joint measurements published by joint_io once per control period.
struct JointState {
  Header header;
  double t_s = 0.0;
  std::array<double, 2> q_rad{};
  std::array<double, 2> qd_rad_s{};
  std::array<double, 2> tau_applied_Nm{};
  std::uint32_t mode = 0;
};

/// Torque command answering one JointState (answered_seq / answered_stamp_ns echo its header).
struct JointCommand {
  Header header;
  std::uint64_t answered_seq = 0;
  std::uint64_t answered_stamp_ns = 0;
  std::array<double, 2> tau_Nm{};
};

/// Bias-compensated force/torque reading and whether it lies within the sensor's range.
struct Wrench {
  Header header;
  std::array<double, 3> force_N{};
  std::array<double, 3> torque_Nm{};
  bool in_range = false;
};

/// Desired task-space position, velocity and acceleration at trajectory time t_s.
struct CartesianSetpoint {
  Header header;
  double t_s = 0.0;
  std::array<double, 2> x_d_m{};
  std::array<double, 2> xd_d_m_s{};
  std::array<double, 2> xdd_d_m_s2{};
};

/// Everything the controller computed in one cycle, so that a run can be scored from a recording.
struct ControllerState {
  Header header;
  double t_s = 0.0;
  double V_dot = 0.0;
  bool near_singular = false;
  std::uint64_t answered_seq = 0;
  std::array<double, 2> xi_m{};
  std::array<double, 2> xi_dot_m_s{};
  std::array<double, 2> x_m{};
  std::array<double, 2> x_d_m{};
  std::array<double, 2> x_fe_m{};
  std::array<double, 2> f_e_N{};
  double V = 0.0;
  std::array<double, 2> tau_Nm{};
  std::uint8_t law = 0;
  std::uint8_t mode = 0;
};

/// Mode or arming command for one component (target, <= 32 chars).
struct ModeCommand {
  Header header;
  std::string target;
  std::uint8_t command = 0;
};

/// Health report of one component: mode, reason (<= 128 chars), event counters and latencies.
struct Diagnostics {
  Header header;
  std::string component;
  std::uint8_t mode = 0;
  std::string reason;
  std::uint64_t deadline_missed = 0;
  std::uint64_t liveliness_lost = 0;
  std::uint64_t samples_rejected = 0;
  std::uint64_t overruns = 0;
  double latency_p50_us = 0.0;
  double latency_p99_us = 0.0;
  double latency_max_us = 0.0;
  std::uint64_t torque_rate_limited = 0;  ///< Torques cut by joint_io's rate limit.
};

/// Raw joint reading of the simulated hardware at sample time t_s (the encoder card).
struct PlantJoints {
  Header header;
  double t_s = 0.0;
  std::array<double, 2> q_rad{};
  std::array<double, 2> qd_rad_s{};
  bool has_velocity = false;
};

/// Raw F/T reading of the simulated sensor at t_s: fx, fy, fz [N], tx, ty, tz [N·m], sensor frame.
struct PlantWrench {
  Header header;
  double t_s = 0.0;
  std::array<double, 6> raw{};
};

/// Torque that joint_io applies to the amplifiers, answering one PlantJoints sample.
struct ActuatorCommand {
  Header header;
  std::uint64_t answered_seq = 0;
  std::array<double, 2> tau_Nm{};
};

/// Ground truth of the simulated arm at t_s, for evaluation only.
struct PlantTruth {
  Header header;
  double t_s = 0.0;
  std::array<double, 2> q_rad{};
  std::array<double, 2> qd_rad_s{};
  std::array<double, 2> x_m{};
  std::array<double, 2> f_e_N{};
  std::array<double, 2> tau_Nm{};
};

/// Identifies a message type across the type-erased backend boundary.
enum class MessageType {
  kJointState,
  kJointCommand,
  kWrench,
  kCartesianSetpoint,
  kControllerState,
  kModeCommand,
  kDiagnostics,
  kPlantJoints,
  kPlantWrench,
  kActuatorCommand,
  kPlantTruth,
};

/// Maps a value type to its MessageType tag and its IDL type name (identical for both vendors).
template <class T>
struct MessageTraits;

#define IMP_MSG_MESSAGE_TRAITS(Type)                             \
  template <>                                                    \
  struct MessageTraits<Type> {                                   \
    static constexpr MessageType kType = MessageType::k##Type;   \
    static constexpr const char* kTypeName = "imp_msgs::" #Type; \
  }

IMP_MSG_MESSAGE_TRAITS(JointState);
IMP_MSG_MESSAGE_TRAITS(JointCommand);
IMP_MSG_MESSAGE_TRAITS(Wrench);
IMP_MSG_MESSAGE_TRAITS(CartesianSetpoint);
IMP_MSG_MESSAGE_TRAITS(ControllerState);
IMP_MSG_MESSAGE_TRAITS(ModeCommand);
IMP_MSG_MESSAGE_TRAITS(Diagnostics);
IMP_MSG_MESSAGE_TRAITS(PlantJoints);
IMP_MSG_MESSAGE_TRAITS(PlantWrench);
IMP_MSG_MESSAGE_TRAITS(ActuatorCommand);
IMP_MSG_MESSAGE_TRAITS(PlantTruth);

#undef IMP_MSG_MESSAGE_TRAITS

}  // namespace imp::msg
