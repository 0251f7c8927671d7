#include "imp/safe_hold.h"

#include "imp/config_range.h"

namespace imp {

Vec2 LoadTorqueLimits(const ConfigNode& joint_io, const Vec2& fallback) {
  const Vec2 limit = joint_io.GetVec2("tau_limit_Nm", fallback);
  if (!(limit.array() > 0).all()) joint_io["tau_limit_Nm"].Fail("limits must be positive");
  CheckRange(joint_io, "tau_limit_Nm", limit, {0, 1e4, "N·m"});
  return limit;
}

Vec2 LoadHoldDamping(const ConfigNode& safety, const Vec2& fallback) {
  const Vec2 damping = safety.GetVec2("damping_Nms_rad", fallback);
  if ((damping.array() < 0).any()) safety["damping_Nms_rad"].Fail("must be >= 0");
  CheckRange(safety, "damping_Nms_rad", damping, {0, 1e4, "N·m·s/rad"});
  return damping;
}

SafeHoldConfig LoadSafeHoldConfig(const std::optional<ConfigNode>& joint_io) {
  SafeHoldConfig c;
  if (!joint_io) return c;
  c.tau_limit_Nm = LoadTorqueLimits(*joint_io, c.tau_limit_Nm);
  if (const auto safety = joint_io->Find("safety")) {
    c.damping_Nms_rad = LoadHoldDamping(*safety, c.damping_Nms_rad);
  }
  return c;
}

}  // namespace imp
