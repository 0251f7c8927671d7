#pragma once
// The QoS of every stream, from one YAML file shared by both vendors (DESIGN §3).

#include <string>

#include "imp/config_node.h"
#include "imp/contract/topic_qos.h"

namespace imp::contract {

/// Simulated (lockstep) or real (wall) time; chosen at launch, same binaries.
enum class ClockMode { kWall, kLockstep };
ClockMode ParseClockMode(const std::string& name);  ///< "wall" or "lockstep"; throws imp::Error.
const char* ClockModeName(ClockMode mode);

/// How many steps a `periodic_ahead` stream runs ahead of the JointState of its step in
/// lockstep: the trajectory_generator writes CartesianSetpoint k + 1 on JointState k. Its
/// history keeps at least this many + 1 samples there (docs/qos.md).
inline constexpr int kStepsAhead = 1;

/// QoS per class of stream for one clock mode.
struct QosProfile {
  TopicQos periodic;        ///< JointState, JointCommand, Wrench, plant I/O.
  TopicQos periodic_ahead;  ///< CartesianSetpoint: periodic, published a step ahead.
  TopicQos state;           ///< ControllerState, plant truth.
  TopicQos diagnostics;
  TopicQos command;  ///< ModeCommand: reliable, transient local.
};

/// Reads the file's `wall:` or `lockstep:` section (both are checked). Deadlines and leases are
/// given in periods of h (`deadline_periods`) or in seconds (`deadline_s`), at most one day.
/// `periodic_ahead` is `periodic` unless the section gives it its own entry; in lockstep its
/// history keeps all or at least kStepsAhead + 1 samples (raised to that when taken from
/// `periodic`, refused below it when given). Errors are imp::Error "file:line:col: key: reason".
QosProfile LoadQosProfile(const std::string& path, ClockMode mode, double h_s);

}  // namespace imp::contract
