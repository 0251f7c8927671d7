// One control cycle of the paper's law computed by a downstream project against the installed
// Imp::core, written into the installed message type. Exits 0 and prints the torque when the
// cycle holds the arm still at rest (a = 0, f_e = 0 must give τ = g(q) + f_r(0) = g(q)).
#include <cmath>
#include <cstdio>

#include "imp/arm_model.h"
#include "imp/contract/messages.h"
#include "imp/impedance_law.h"
#include "imp/inverse_dynamics.h"

int main() {
  const imp::TwoLinkParameters arm;  // Table 1
  const imp::Vec2 q(0.3, 0.9), qd = imp::Vec2::Zero();
  imp::ArmTerms terms;
  imp::ComputeArmTerms(arm, q, qd, &terms);

  const imp::ImpedanceGains gains;  // Table 3
  const imp::Vec2 xi = imp::Vec2::Zero(), xi_dot = imp::Vec2::Zero();
  const imp::Vec2 a = imp::DesignToolAcceleration(
      imp::Vec2::Zero(), imp::Vec2::Zero(), gains.Kp * xi, xi_dot, gains.Md, gains.Kv);  // (18)
  const imp::TorqueResult tau =
      imp::InverseDynamicsTorque(terms, a, imp::Vec2::Zero(), imp::SingularityPolicy{});  // (14)

  imp::msg::JointCommand command;
  command.tau_Nm = {tau.tau_Nm.x(), tau.tau_Nm.y()};
  std::printf("tau = [%.9f, %.9f] N·m, g(q) = [%.9f, %.9f] N·m\n", command.tau_Nm[0],
              command.tau_Nm[1], terms.g.x(), terms.g.y());
  const bool holds = (tau.tau_Nm - terms.g).norm() < 1e-9 && terms.g.norm() > 1;
  return holds ? 0 : 1;
}
