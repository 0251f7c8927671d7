#pragma once
// Environment: a flat wall modelled as a stiff spring (paper eq. 6) with optional contact damping
// and Coulomb friction of the tool sliding on its surface.

#include "imp/types.h"

namespace imp {

/// A plane wall in the task plane. `normal` is a unit vector pointing into the wall material;
/// the free side is where normal·(x − point) < 0.
struct Wall {
  Vec2 point_m{0.98, 0.0};          ///< Any point of the surface, x_e [m].
  Vec2 normal{1.0, 0.0};            ///< Unit normal into the wall.
  double k_e_N_m = 1.0e4;           ///< Stiffness k_e [N/m] (6).
  double b_e_Ns_m = 0.0;            ///< Contact damping, only while penetrating [N·s/m].
  double mu = 0.0;                  ///< Coulomb friction coefficient of tool on surface.
  double slip_velocity_m_s = 1e-3;  ///< Velocity scale of the smooth friction sign [m/s].
};

/// Force f_e [N] that the tool exerts on the wall, in the base frame (the paper's convention:
/// the arm feels −f_e, eq. 5). Normal part k_e·δ + b_e·δ̇ (never pulling), tangential part
/// μ·f_n·tanh(v_t / v_s) along the sliding direction.
Vec2 ContactForce(const Wall& wall, const Vec2& x_m, const Vec2& xd_m_s);

/// Throws imp::Error if the wall's parameters are not physical (non-unit normal, negative gains).
void ValidateWall(const Wall& wall, const char* where);

}  // namespace imp
