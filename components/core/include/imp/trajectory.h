#pragma once
// Desired motion: cubic joint-space segments (eq. 26) mapped to task space (eqs. 27–28) with
// exact derivatives ẋ_d = J q̇_d and ẍ_d = J q̈_d + J̇ q̇_d.

#include <vector>

#include "imp/arm_model.h"
#include "imp/types.h"

namespace imp {

/// One cubic from q0 at t0 to qf at tf with zero velocity at both ends (26).
struct CubicSegment {
  double t0_s = 0.0;
  double tf_s = 10.0;
  Vec2 q0_rad = Vec2::Zero();
  Vec2 qf_rad = Vec2::Zero();
};

/// Desired joint motion at one instant.
struct JointReference {
  Vec2 q_rad, qd_rad_s, qdd_rad_s2;
};

/// Desired task motion at one instant: the CartesianSetpoint payload.
struct TaskReference {
  double t_s = 0.0;
  Vec2 x_d_m, xd_d_m_s, xdd_d_m_s2;
};

/// A list of segments, contiguous in time. Before the first segment the start is held, after
/// the last one its end.
class JointTrajectory {
 public:
  /// Throws imp::Error unless segments are non-empty, each has tf > t0, and each starts where
  /// (and when) the previous one ended.
  explicit JointTrajectory(std::vector<CubicSegment> segments);

  JointReference Evaluate(double t_s) const;
  double end_time_s() const { return segments_.back().tf_s; }
  const std::vector<CubicSegment>& segments() const { return segments_; }

 private:
  std::vector<CubicSegment> segments_;
};

/// Eq. (26) and its exact first and second derivatives, for t clamped to [t0, tf].
JointReference EvaluateCubic(const CubicSegment& s, double t_s);

/// Maps a joint reference to task space (27–28, 2–3).
TaskReference ToTaskSpace(const TwoLinkParameters& model, const JointReference& r, double t_s);

}  // namespace imp
