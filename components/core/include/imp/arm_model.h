#pragma once
// Model of the vertical-plane two-link direct-drive arm (DESIGN §5, paper eqs. 2–5, 27–28).
// Angles are measured from the downward vertical, q2 relative to link 1; gravity acts along −y.

#include "imp/types.h"

namespace imp {

/// Constant parameters of the arm (the Pinocchio "model"); SI units throughout.
struct TwoLinkParameters {
  double m1_kg = 23.902;          ///< Mass of link 1.
  double m2_kg = 3.880;           ///< Mass of link 2 (with the F/T sensor and tool as identified).
  double lc1_m = 0.091;           ///< Shoulder to centre of mass of link 1.
  double lc2_m = 0.048;           ///< Elbow to centre of mass of link 2.
  double I1_kgm2 = 1.266;         ///< Inertia of link 1 about its centre of mass.
  double I2_kgm2 = 0.093;         ///< Inertia of link 2 about its centre of mass.
  double l1_m = 0.45;             ///< Length of link 1.
  double l2_m = 0.68;             ///< Elbow to contact point (tool tip).
  double g_m_s2 = 9.81;           ///< Gravitational acceleration.
  Vec2 fv_Nms_rad{2.288, 0.175};  ///< Viscous friction coefficients.
  Vec2 fc_Nm{7.17, 1.734};        ///< Coulomb friction levels.
  /// Velocity scale of the smooth sign tanh(q̇/ε) used for Coulomb friction [rad/s].
  double coulomb_epsilon_rad_s = 0.005;
};

/// Kinematic and dynamic terms of eqs. (2)–(5) at one state (q, q̇): the per-cycle "data".
/// Controllers only ever see these, so another arm model needs only its own ComputeArmTerms.
struct ArmTerms {
  Vec2 x;        ///< Tool position K(q) [m] (27–28).
  Mat2 J;        ///< Analytic Jacobian ∂K/∂q [m/rad] (2).
  Vec2 Jdot_qd;  ///< J̇(q, q̇) q̇ [m/s²] (3).
  Vec2 xd;       ///< Tool velocity J q̇ [m/s] (2).
  Mat2 M;        ///< Inertia matrix [kg·m²].
  Vec2 C_qd;     ///< Coriolis and centripetal torques C(q, q̇) q̇ [N·m].
  Vec2 g;        ///< Gravity torques g(q) [N·m].
  Vec2 f_r;      ///< Friction torques f_r(q̇), viscous + smooth Coulomb [N·m].
};

Vec2 ForwardKinematics(const TwoLinkParameters& p, const Vec2& q);            // (27–28)
Mat2 Jacobian(const TwoLinkParameters& p, const Vec2& q);                     // (2)
Mat2 JacobianDot(const TwoLinkParameters& p, const Vec2& q, const Vec2& qd);  // (3)
Mat2 Inertia(const TwoLinkParameters& p, const Vec2& q);                      // M(q)
Mat2 Coriolis(const TwoLinkParameters& p, const Vec2& q, const Vec2& qd);     // C(q, q̇)
Vec2 Gravity(const TwoLinkParameters& p, const Vec2& q);                      // g(q)
Vec2 Friction(const TwoLinkParameters& p, const Vec2& qd);                    // f_r(q̇)

/// Orientation R(φ), φ = q1 + q2, of the tool (and F/T sensor) frame in the base frame.
Mat2 ToolRotation(const Vec2& q);

/// Fills every term of ArmTerms at (q, q̇); allocates nothing.
void ComputeArmTerms(const TwoLinkParameters& p, const Vec2& q, const Vec2& qd, ArmTerms* out);

/// Kinetic plus gravitational potential energy [J] (zero potential at the shoulder height).
double MechanicalEnergy(const TwoLinkParameters& p, const Vec2& q, const Vec2& qd);

/// The parameters with a point mass [kg] rigidly added at the tool tip (distance l2 on link 2),
/// keeping m2, lc2 and I2 physically consistent.
TwoLinkParameters WithTipPayload(const TwoLinkParameters& p, double payload_kg);

/// A parameter that breaks its physical bound: the field's name ("m1_kg", …) and why.
struct InvalidParameter {
  const char* field = nullptr;  ///< nullptr: every parameter is valid.
  const char* reason = "";
};
/// The first field that is not physical (masses, lengths, inertias, ε positive; lc, g and
/// frictions non-negative), or {nullptr} if none.
InvalidParameter FindInvalidParameter(const TwoLinkParameters& p);
/// Throws imp::Error "<where>: <field>: <reason>" if FindInvalidParameter finds one.
void ValidateParameters(const TwoLinkParameters& p, const char* where);

}  // namespace imp
