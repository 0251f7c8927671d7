#pragma once
// Impedance-controller step: one cycle of the inverse-dynamics law (14) with the control
// acceleration (18) of a registered potential (23, 24, ...) or (25), the force filter (46) and
// the monitoring terms V (17), V̇ (20).
//
// Process (components/impedance_controller): one cycle per JointState.
//   subscribes JointState, Wrench, CartesianSetpoint; publishes JointCommand, ControllerState.

#include "imp/arm_model.h"
#include "imp/config_node.h"
#include "imp/design_check.h"
#include "imp/force_filter.h"
#include "imp/impedance_law.h"
#include "imp/inverse_dynamics.h"
#include "imp/signals.h"
#include "imp/trajectory.h"
#include "impedance_controller/input_guard.h"

namespace imp {

struct ControllerConfig {
  Law law = ParseLaw("pd");  ///< `controller.law`: NAME or {name: NAME, params: {...}}
  ImpedanceGains gains;
  double h_s = 0.0025;
  SingularityPolicy singularity;
  /// The Wrench arrives in the sensor frame, rotated by φ = q1 + q2 from the base frame.
  bool force_in_sensor_frame = true;
  InputGuardConfig guard;  ///< `controller.safety`: input checks and safe-reaction triggers.
};

/// Reads `controller.law`: a registered name (imp/potential_registry.h), or {name, params} with
/// the potential's parameters; an unknown name or parameter fails at its line.
Law LoadLaw(const ConfigNode& law);

/// Reads `controller:` and refuses designs that break Theorem 3.1 (eq. 33). A non-empty
/// `law_override` (the --law option) replaces `law` and is checked against the gains alike.
ControllerConfig LoadControllerConfig(const ConfigNode& section, double h_s,
                                      const std::string& law_override = "");

/// The design check (imp/design_check.h) as this controller alone can make it: free space, the
/// velocity differenced by joint_io (the paper's, its default), the ball 2 (l1 + l2) of `arm`.
/// imp_design check adds the wall, joint_io's velocity filter and the peak torque.
DesignCheckSetup ControllerDesignSetup(const ControllerConfig& config,
                                       const TwoLinkParameters& arm);
/// Throws imp::Error "`where`: design check failed: ..." naming every failed row.
void CheckControllerDesign(const ControllerConfig& config, const TwoLinkParameters& arm,
                           const std::string& where);

/// Everything one cycle reads.
struct ControllerInput {
  JointSample joint;
  Vec2 f_sensor_N = Vec2::Zero();  ///< Planar contact force as the sensor reports it.
  TaskReference setpoint;
};

/// Everything one cycle produces: the JointCommand torque and the ControllerState payload.
struct ControllerOutput {
  Vec2 tau_Nm = Vec2::Zero();  ///< τ of (14), before joint_io's saturation.
  ImpedanceError error;
  Vec2 x_m, x_d_m, x_fe_m, f_e_N;  ///< Base frame.
  double V = 0, V_dot = 0;         ///< (17), (20).
  double sigma_min = 0;            ///< Smallest singular value of J [m/rad].
  bool near_singular = false;
};

/// The controller's read → update → write cycle over a constant nominal model; allocation-free.
class ImpedanceController {
 public:
  /// Throws imp::Error if the gains break Theorem 3.1 or the filter is not stable.
  ImpedanceController(const TwoLinkParameters& nominal, const ControllerConfig& config);

  ControllerOutput Update(const ControllerInput& in);
  void Reset() { filter_.Reset(); }
  const ControllerConfig& config() const { return config_; }

 private:
  TwoLinkParameters model_;
  ControllerConfig config_;
  ForceFilter filter_;
  ArmTerms terms_;
};

}  // namespace imp
