#include "imp/trajectory.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "imp/error.h"

namespace imp {

JointTrajectory::JointTrajectory(std::vector<CubicSegment> segments)
    : segments_(std::move(segments)) {
  ThrowUnless(!segments_.empty(), "trajectory: at least one segment is required");
  for (size_t i = 0; i < segments_.size(); ++i) {
    const CubicSegment& s = segments_[i];
    const std::string at = "trajectory.segments[" + std::to_string(i) + "]: ";
    ThrowUnless(std::isfinite(s.t0_s) && std::isfinite(s.tf_s) && s.tf_s > s.t0_s,
                at + "tf_s must be greater than t0_s");
    ThrowUnless(s.q0_rad.allFinite() && s.qf_rad.allFinite(), at + "joint values must be finite");
    if (i == 0) continue;
    const CubicSegment& prev = segments_[i - 1];
    ThrowUnless(std::abs(s.t0_s - prev.tf_s) < 1e-12,
                at + "must start when the previous segment ends (t0_s = " +
                    std::to_string(prev.tf_s) + ")");
    ThrowUnless((s.q0_rad - prev.qf_rad).cwiseAbs().maxCoeff() < 1e-12,
                at + "must start where the previous segment ends");
  }
}

JointReference JointTrajectory::Evaluate(double t_s) const {
  // Segments are few (a handful); a linear scan keeps this allocation-free and obvious.
  for (const CubicSegment& s : segments_) {
    if (t_s < s.tf_s) return EvaluateCubic(s, t_s);
  }
  return EvaluateCubic(segments_.back(), t_s);
}

JointReference EvaluateCubic(const CubicSegment& s, double t_s) {
  const double T = s.tf_s - s.t0_s;
  const double tau = std::clamp(t_s - s.t0_s, 0.0, T);
  const Vec2 dq = s.qf_rad - s.q0_rad;  // Δq
  JointReference r;
  r.q_rad = s.q0_rad + 3.0 * dq / (T * T) * tau * tau - 2.0 * dq / (T * T * T) * tau * tau * tau;
  if (t_s < s.t0_s || t_s >= s.tf_s) {
    r.qd_rad_s.setZero();
    r.qdd_rad_s2.setZero();
  } else {
    r.qd_rad_s = 6.0 * dq / (T * T) * tau - 6.0 * dq / (T * T * T) * tau * tau;
    r.qdd_rad_s2 = 6.0 * dq / (T * T) - 12.0 * dq / (T * T * T) * tau;
  }
  return r;
}

TaskReference ToTaskSpace(const TwoLinkParameters& model, const JointReference& r, double t_s) {
  const Mat2 J = Jacobian(model, r.q_rad);
  TaskReference x;
  x.t_s = t_s;
  x.x_d_m = ForwardKinematics(model, r.q_rad);  // (27–28)
  x.xd_d_m_s = J * r.qd_rad_s;                  // (2)
  x.xdd_d_m_s2 = J * r.qdd_rad_s2 + JacobianDot(model, r.q_rad, r.qd_rad_s) * r.qd_rad_s;  // (3)
  return x;
}

}  // namespace imp
