#pragma once
// The safe reaction for a vertical arm: hold it against gravity and damp its motion, so that
// losing the controller neither drops the arm nor lets it swing (DESIGN §7).

#include "imp/arm_model.h"

namespace imp {

/// τ = g(q) − D q̇ on the nominal model, saturated to ±tau_limit [N·m].
inline Vec2 SafeHoldTorque(const TwoLinkParameters& nominal, const Vec2& damping_Nms_rad,
                           const Vec2& tau_limit_Nm, const Vec2& q_rad, const Vec2& qd_rad_s) {
  const Vec2 tau = Gravity(nominal, q_rad) - damping_Nms_rad.cwiseProduct(qd_rad_s);
  return tau.cwiseMax(-tau_limit_Nm).cwiseMin(tau_limit_Nm);
}

}  // namespace imp
