#include "imp/contact.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "imp/error.h"

namespace imp {

Vec2 ContactForce(const Wall& wall, const Vec2& x_m, const Vec2& xd_m_s) {
  const double penetration = wall.normal.dot(x_m - wall.point_m);
  if (penetration <= 0.0) return Vec2::Zero();
  const double f_n =
      std::max(0.0, wall.k_e_N_m * penetration + wall.b_e_Ns_m * wall.normal.dot(xd_m_s));
  const Vec2 tangent{-wall.normal(1), wall.normal(0)};
  const double v_t = tangent.dot(xd_m_s);
  const double f_t = wall.mu * f_n * std::tanh(v_t / wall.slip_velocity_m_s);
  return f_n * wall.normal + f_t * tangent;
}

void ValidateWall(const Wall& wall, const char* where) {
  const std::string at = std::string(where) + ": ";
  ThrowUnless(std::abs(wall.normal.norm() - 1.0) < 1e-9, at + "wall normal must be a unit vector");
  ThrowUnless(wall.k_e_N_m > 0, at + "k_e_N_m must be positive");
  ThrowUnless(wall.b_e_Ns_m >= 0, at + "b_e_Ns_m must be >= 0");
  ThrowUnless(wall.mu >= 0, at + "mu must be >= 0");
  ThrowUnless(wall.slip_velocity_m_s > 0, at + "slip_velocity_m_s must be positive");
}

}  // namespace imp
