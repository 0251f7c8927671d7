#include "trajectory_generator/trajectory_generator.h"

#include <cmath>
#include <vector>

#include "imp/config_range.h"
#include "imp/error.h"

namespace imp {

JointTrajectory LoadTrajectory(const ConfigNode& n) {
  n.AllowOnly({"segments"});
  const ConfigNode list = n["segments"];
  if (!list.IsSequence() || list.size() == 0) list.Fail("expected a non-empty list of segments");
  constexpr double kDeg = M_PI / 180.0;
  std::vector<CubicSegment> segments;
  for (size_t i = 0; i < list.size(); ++i) {
    const ConfigNode s = list.At(i);
    s.AllowOnly({"t0_s", "tf_s", "q0_deg", "qf_deg"});
    CubicSegment c;
    c.t0_s = s["t0_s"].AsDouble();
    c.tf_s = s["tf_s"].AsDouble();
    c.q0_rad = s["q0_deg"].AsVec2() * kDeg;
    c.qf_rad = s["qf_deg"].AsVec2() * kDeg;
    if (c.tf_s <= c.t0_s) s["tf_s"].Fail("must be greater than t0_s");
    CheckRange(s, "t0_s", c.t0_s, {0, 3600, "s"});  // timing.duration_s is at most 3600 s
    CheckRange(s, "tf_s", c.tf_s, {0, 3600, "s"});
    CheckRange(s, "q0_deg", Vec2(c.q0_rad / kDeg), {-360, 360, "deg"});
    CheckRange(s, "qf_deg", Vec2(c.qf_rad / kDeg), {-360, 360, "deg"});
    segments.push_back(c);
  }
  try {
    return JointTrajectory(std::move(segments));
  } catch (const Error& e) {
    throw Error(n.Where() + ": " + e.what());
  }
}

TrajectoryGenerator::TrajectoryGenerator(const TwoLinkParameters& nominal,
                                         JointTrajectory trajectory)
    : model_(nominal), trajectory_(std::move(trajectory)) {}

TaskReference TrajectoryGenerator::Update(double t_s) const {
  return ToTaskSpace(model_, trajectory_.Evaluate(t_s), t_s);
}

}  // namespace imp
