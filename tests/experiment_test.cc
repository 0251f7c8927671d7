// The paper's experiment on the simulated plant: what the theory promises under the ideal
// profile, and the ordering of the laws under the rig profile.

#include "experiment/experiment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace imp {
namespace {

const Law kLaws[] = {ParseLaw("pd"), ParseLaw("tanhd"), ParseLaw("hogan")};

SystemConfig Load(const char* profile) { return LoadSystemConfig(IMP_DEFAULT_CONFIG, profile); }

TEST(IdealProfile, AllLawsTrackThePaperTaskWithinAMillimetre) {
  const SystemConfig c = Load("ideal");
  for (Law law : kLaws) {
    const RunMetrics m = RunExperiment(c, law);
    EXPECT_LT(m.xi_L2_m, 1e-3) << LawName(law);
    EXPECT_GT(m.f_max_N, 1.0) << LawName(law) << ": the task must reach the wall";
    EXPECT_EQ(m.samples, 4000);
  }
}

TEST(IdealProfile, ImpedanceErrorAndItsRateTendToZero) {
  // Eqs. (10)–(11), Theorem 3.1's promise for the design-tool laws: after the motion ends
  // (t_f = 10 s) the arm rests against the wall. (Hogan's law only makes x̃ obey the impedance;
  // its ξ decays with the slow pole −k_d/b_d ≈ −0.4 s⁻¹ and is not covered by the theorem.)
  SystemConfig c = Load("ideal");
  c.duration_s = 16.0;
  for (Law law : {ParseLaw("pd"), ParseLaw("tanhd")}) {
    double peak_xi = 0, late_xi = 0, late_xi_dot = 0;
    RunExperiment(c, law, [&](const CycleRecord& r) {
      peak_xi = std::max(peak_xi, r.xi_m.norm());
      if (r.t_s >= 15.0) {
        late_xi = std::max(late_xi, r.xi_m.norm());
        late_xi_dot = std::max(late_xi_dot, r.xi_dot_m_s.norm());
      }
    });
    EXPECT_GT(peak_xi, 1e-5) << LawName(law);
    EXPECT_LT(late_xi, 1e-2 * peak_xi) << LawName(law);
    EXPECT_LT(late_xi_dot, 1e-5) << LawName(law);
  }
}

TEST(IdealProfile, LyapunovFunctionDecreasesToZeroFromAPerturbedStart) {
  // Free motion (wall out of reach), a constant reference, the arm started 2° off on both joints.
  SystemConfig c = Load("ideal");
  c.plant.wall.point_m = Vec2(10.0, 0.0);
  const JointReference start = c.trajectory.Evaluate(0.0);
  c.trajectory = JointTrajectory({CubicSegment{0.0, 1.0, start.q_rad, start.q_rad}});
  c.initial_offset_rad = Vec2(2.0, -2.0) * M_PI / 180.0;
  c.duration_s = 3.0;
  for (Law law : {ParseLaw("pd"), ParseLaw("tanhd")}) {
    std::vector<double> V;
    RunExperiment(c, law, [&](const CycleRecord& r) { V.push_back(r.V); });
    ASSERT_GT(V.front(), 1e-3);
    // Stated tolerance: V may rise by at most 1e-5·V(0) in one period, and by 1e-4·V(0) summed
    // over the run. Continuous-time V̇ (20) is negative; the sampled loop is not exactly the
    // continuous one where q̇ crosses the steep region of the Coulomb term tanh(q̇/ε) (seen:
    // 2.3e-6·V(0) at q̇ ≈ 0.01 rad/s).
    double total_rise = 0;
    for (size_t k = 1; k < V.size(); ++k) {
      ASSERT_LE(V[k], V[k - 1] + 1e-5 * V.front()) << LawName(law) << " at k = " << k;
      total_rise += std::max(0.0, V[k] - V[k - 1]);
    }
    EXPECT_LT(total_rise, 1e-4 * V.front()) << LawName(law);
    EXPECT_LT(V.back(), 1e-8 * V.front()) << LawName(law);
  }
}

TEST(IdealProfile, SteadyContactForceIsTheSeriesStiffnessTimesPenetrationOfTheReference) {
  SystemConfig c = Load("ideal");
  c.duration_s = 30.0;
  const double kd = c.controller.gains.Kd(0, 0), ke = c.plant.wall.k_e_N_m;
  const double x_e = c.plant.wall.point_m(0);
  const double x_d = ToTaskSpace(c.nominal, c.trajectory.Evaluate(30.0), 30.0).x_d_m(0);
  const double expected = kd * ke / (kd + ke) * (x_d - x_e);
  for (Law law : kLaws) {
    Vec2 f_final = Vec2::Zero();
    RunExperiment(c, law, [&](const CycleRecord& r) { f_final = r.f_e_true_N; });
    EXPECT_NEAR(f_final(0), expected, 0.05 * expected) << LawName(law);
  }
}

TEST(RigProfile, TanhDAndPdTrackClosely_HoganFarWorse) {
  const SystemConfig c = Load("rig");
  const double pd = RunExperiment(c, ParseLaw("pd")).xi_L2_m;
  const double tanhd = RunExperiment(c, ParseLaw("tanhd")).xi_L2_m;
  const double hogan = RunExperiment(c, ParseLaw("hogan")).xi_L2_m;
  // With millimetre errors tanh(ξ) = ξ(1 − ξ²/3 …): Tanh-D equals PD to first order, so the
  // ordering Tanh-D ≤ PD is asserted to a relative 1e-3 (the paper's 13% gap is not physics
  // this model can produce; see docs/profiles.md).
  EXPECT_LE(tanhd, pd * (1 + 1e-3));
  EXPECT_LT(pd, hogan);
  EXPECT_GE(hogan, 5.0 * pd);
}

TEST(Reproduction, IsDeterministic) {
  const SystemConfig c = Load("rig");
  const RunMetrics a = RunExperiment(c, ParseLaw("tanhd"));
  const RunMetrics b = RunExperiment(c, ParseLaw("tanhd"));
  EXPECT_EQ(a.xi_L2_m, b.xi_L2_m);
  EXPECT_EQ(a.xi_dot_L2_m_s, b.xi_dot_L2_m_s);
  EXPECT_EQ(a.tau_peak_Nm, b.tau_peak_Nm);
  EXPECT_EQ(a.x_final_m, b.x_final_m);
}

}  // namespace
}  // namespace imp
