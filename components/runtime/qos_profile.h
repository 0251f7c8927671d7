#pragma once
// The QoS of every stream, from one YAML file shared by both vendors (DESIGN §3).

#include <string>

#include "imp/config_node.h"
#include "imp/transport/transport.h"
#include "wire/topic_table.h"

namespace imp::runtime {

/// Simulated (lockstep) or real (wall) time; chosen at launch, same binaries.
enum class ClockMode { kWall, kLockstep };
ClockMode ParseClockMode(const std::string& name);  ///< "wall" or "lockstep"; throws imp::Error.
const char* ClockModeName(ClockMode mode);

/// QoS per class of stream for one clock mode.
struct QosProfile {
  transport::TopicQos
      periodic;               ///< JointState, JointCommand, Wrench, CartesianSetpoint, plant I/O.
  transport::TopicQos state;  ///< ControllerState, plant truth.
  transport::TopicQos diagnostics;
  transport::TopicQos command;  ///< ModeCommand: reliable, transient local.
};

/// Reads the file's `wall:` or `lockstep:` section (both are checked). Deadlines and leases are
/// given in periods of h (`deadline_periods`) or in seconds (`deadline_s`), at most one day;
/// errors are imp::Error "file:line:col: key: reason".
QosProfile LoadQosProfile(const std::string& path, ClockMode mode, double h_s);

/// The class's QoS in `profile` (what writers and readers of such a topic use).
const transport::TopicQos& QosOf(const QosProfile& profile, wire::QosClass qos_class);

}  // namespace imp::runtime
