#pragma once
// Simulated plant: the nonlinear arm (eq. 5) with the wall (6), integrated by RK4 on sub-steps
// of h under a zero-order hold on torque, plus encoder and F/T sensor models.
//
// Process (sim/): stands in for the hardware behind joint_io's and force_sensor's devices and
// publishes ground truth for evaluation.

#include <random>

#include "imp/arm_model.h"
#include "imp/contact.h"
#include "imp/types.h"
#include "joint_io/joint_io.h"

namespace imp {

/// Incremental encoders: quantisation and whether the device also measures velocity.
struct EncoderModel {
  double counts_per_rev = 0.0;   ///< 0: exact angles; Table 1: 1,024,000.
  bool reports_velocity = true;  ///< An ideal device; real ones leave q̇ to differentiation.
};

/// F/T sensor: white Gaussian noise and a constant offset per channel, in the sensor frame.
struct FtSensorModel {
  Vec6 noise_std = Vec6::Zero();  ///< [N, N, N, N·m, N·m, N·m]
  Vec6 offset = Vec6::Zero();     ///< Zero drift present at power-on (removed by force_sensor).
  unsigned seed = 1;
};

/// True physical parameters of the simulated hardware.
struct PlantConfig {
  TwoLinkParameters arm;  ///< True arm (may differ from the controller's nominal one).
  Wall wall;
  Vec2 tau_limit_Nm{150.0, 15.0};  ///< The amplifiers cannot exceed Table 1 whatever they get.
  int substeps = 20;               ///< RK4 steps per control period.
  EncoderModel encoder;
  FtSensorModel ft;
};

/// Integrates the arm; sensor reads are at the current instant, torque is held over Step().
class Plant {
 public:
  Plant(const PlantConfig& config, const Vec2& q0_rad, const Vec2& qd0_rad_s);

  /// Advances by h [s] with τ held (saturated to the amplifier limits).
  void Step(const Vec2& tau_Nm, double h_s);

  /// Encoder device reading: quantised angles, and velocity if the device has it.
  JointReading ReadJoints() const;
  /// F/T device reading (fx, fy, fz, tx, ty, tz) in the sensor frame, with noise and offset.
  Vec6 ReadForceTorque();

  // Ground truth.
  const Vec2& q() const { return q_; }
  const Vec2& qd() const { return qd_; }
  Vec2 x() const { return ForwardKinematics(config_.arm, q_); }
  Vec2 xd() const { return Jacobian(config_.arm, q_) * qd_; }
  Vec2 ContactForceNow() const;  ///< f_e [N], base frame.
  double Energy() const { return MechanicalEnergy(config_.arm, q_, qd_); }
  double time_s() const { return t_s_; }
  const PlantConfig& config() const { return config_; }

 private:
  /// State derivative of eq. (5): q̈ = M⁻¹ (τ − C q̇ − g − f_r − Jᵀ f_e).
  void Derivative(const Vec2& q, const Vec2& qd, const Vec2& tau, Vec2* qdd) const;

  PlantConfig config_;
  Vec2 q_, qd_;
  double t_s_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace imp
