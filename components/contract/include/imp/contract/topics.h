#pragma once
// Topic names of the system (docs/messages.md lists types, publishers, subscribers and QoS).

namespace imp::contract {

inline constexpr const char* kJointState = "imp/joint_state";
inline constexpr const char* kJointCommand = "imp/joint_command";
inline constexpr const char* kWrench = "imp/wrench";
inline constexpr const char* kCartesianSetpoint = "imp/cartesian_setpoint";
inline constexpr const char* kControllerState = "imp/controller_state";
inline constexpr const char* kModeCommand = "imp/mode_command";
inline constexpr const char* kDiagnostics = "imp/diagnostics";
// The simulated hardware's raw I/O (what a driver would read from a card).
inline constexpr const char* kPlantJoints = "sim/plant_joints";
inline constexpr const char* kPlantWrench = "sim/plant_wrench";
inline constexpr const char* kActuatorCommand = "sim/actuator_command";
inline constexpr const char* kPlantTruth = "sim/plant_truth";

/// Process modes as carried in Diagnostics.mode and JointState.mode.
enum class Mode : unsigned char {
  kStarting = 0,
  kReady = 1,
  kRunning = 2,
  kSafeStop = 3,
  kFault = 4
};
const char* ModeName(Mode mode);

/// ModeCommand.command values.
enum class Command : unsigned char { kRun = 1, kStop = 2 };

}  // namespace imp::contract
