#include "imp/system_file.h"

#include "imp/arm_config.h"

namespace imp {
namespace {

// Longest task: the scorer keeps every ControllerState of a run (1.44 million at h = 2.5 ms).
constexpr double kMaxDuration_s = 3600.0;

Timing LoadTiming(const ConfigNode& timing) {
  timing.AllowOnly({"h_s", "duration_s"});
  Timing t;
  t.h_s = timing["h_s"].AsDouble();
  if (t.h_s < 1e-5 || t.h_s > 0.1) timing["h_s"].Fail("must be in [1e-5, 0.1] s");
  t.duration_s = timing["duration_s"].AsDouble();
  if (t.duration_s <= 0 || t.duration_s > kMaxDuration_s) {
    timing["duration_s"].Fail("must be in (0, 3600] s");
  }
  return t;
}

}  // namespace

SystemFile::SystemFile(ConfigNode root) : root_(std::move(root)) {
  root_.AllowOnly(
      {"robot", "timing", "trajectory", "controller", "joint_io", "force_sensor", "plant"});
  timing_ = LoadTiming(root_["timing"]);
}

SystemFile SystemFile::Load(const std::string& path) {
  return SystemFile(ConfigNode::LoadFile(path));
}

TwoLinkParameters SystemFile::LoadRobot() const {
  const auto robot = Section("robot");
  return robot ? LoadTwoLinkParameters(*robot) : TwoLinkParameters{};
}

}  // namespace imp
