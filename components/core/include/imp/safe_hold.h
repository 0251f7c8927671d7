#pragma once
// The safe reaction for a vertical arm: hold it against gravity and damp its motion, so that
// losing the controller neither drops the arm nor lets it swing (DESIGN §7). joint_io and the
// controller both hold the arm this way, with the actuator limits and damping of `joint_io:`.

#include <optional>

#include "imp/arm_model.h"
#include "imp/config_node.h"

namespace imp {

/// The safe hold's parameters.
struct SafeHoldConfig {
  Vec2 tau_limit_Nm{150.0, 15.0};   ///< Actuator limits (Table 1), `joint_io.tau_limit_Nm`.
  Vec2 damping_Nms_rad{20.0, 2.0};  ///< D of τ = g(q) − D q̇, `joint_io.safety.damping_Nms_rad`.
};

/// `tau_limit_Nm` of a `joint_io:` section (each positive), else `fallback`.
Vec2 LoadTorqueLimits(const ConfigNode& joint_io, const Vec2& fallback);
/// `damping_Nms_rad` of a `joint_io.safety:` section (each >= 0), else `fallback`.
Vec2 LoadHoldDamping(const ConfigNode& safety, const Vec2& fallback);
/// Just these two keys of a `joint_io:` section (absent: the defaults), for a process that holds
/// the arm itself but does not own joint_io's section (the controller).
SafeHoldConfig LoadSafeHoldConfig(const std::optional<ConfigNode>& joint_io);

/// τ = g(q) − D q̇ on the nominal model, saturated to ±tau_limit [N·m].
inline Vec2 SafeHoldTorque(const TwoLinkParameters& nominal, const Vec2& damping_Nms_rad,
                           const Vec2& tau_limit_Nm, const Vec2& q_rad, const Vec2& qd_rad_s) {
  const Vec2 tau = Gravity(nominal, q_rad) - damping_Nms_rad.cwiseProduct(qd_rad_s);
  return tau.cwiseMax(-tau_limit_Nm).cwiseMin(tau_limit_Nm);
}

}  // namespace imp
