#pragma once
// Runs a study (design/study.h) over the in-process simulation on a pool of threads: every design
// (law × gain combination) once as configured, with its design check, and with --runs N also N
// times under per-run draws of the uncertain quantities — the same draws for every design, so
// that designs compare paired. One experiment per task; results land by index, so they do not
// depend on the number of threads or the order the tasks finish in.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "design/study.h"
#include "imp/metrics.h"

namespace imp::tools {

/// One design of the study: a law and its gains.
struct Design {
  Law law;
  ImpedanceGains gains;
  size_t law_index = 0;  ///< Its entry in Study::laws (and Study::law_yaml).
};

/// The quantities drawn for one Monte Carlo run (the profile's values where nothing is drawn).
struct Draw {
  Vec2 coulomb_scale, inertia_scale;
  double wall_x_m = 0;
  unsigned sensor_seed = 0;
};

/// The figures of one experiment.
struct RunFigures {
  bool ran = false;  ///< false: the controller refused the gains (no numbers).
  double xi_L2_m = NAN, xi_dot_L2_m_s = NAN;  ///< (29), (30)
  double f_max_N = NAN;                       ///< max_t ‖f_e‖
  double tau_peak_ratio = NAN;                ///< max_i, t |τ_cmd,i| / τ_i limit of Table 1
  double J_mean = NAN;                        ///< Time mean of (31) with the run's own f_max.
  double saturation_s = NAN;                  ///< Time any |τ_cmd,i| exceeded its limit.
  bool finite = false;                        ///< Every figure finite (a diverged run is not).
};

/// The figures of RunFigures that need more than RunMetrics, from the run's periods in order:
/// the in-process simulation and imp_run --study (from the ControllerStates) feed it alike.
class FiguresAccumulator {
 public:
  /// `h_s`: the period [s]; `tau_limit_Nm`: joint_io's limits of Table 1.
  FiguresAccumulator(double h_s, const Vec2& tau_limit_Nm) : h_s_(h_s), limit_(tau_limit_Nm) {}
  /// One period: ξ, x_d − x_fe, f_e (base frame) [m, N] and the commanded, unsaturated τ [N·m].
  void Add(const Vec2& xi_m, const Vec2& x_r_m, const Vec2& f_e_N, const Vec2& tau_cmd_Nm);
  /// The run's figures with the scores (29–30) and f_max of `m`.
  RunFigures Result(const RunMetrics& m) const;

 private:
  double h_s_;
  Vec2 limit_;
  double xi_ratio_sum_ = 0, f_sq_sum_ = 0, saturated_s_ = 0, tau_ratio_ = 0;
  long n_ = 0;
};

/// One experiment over the in-process simulation with `c` as is (ran = false if the controller
/// refuses its gains): what imp_design sweep computes per run.
RunFigures MeasureRun(const SystemConfig& c);

/// A design's verdict from imp_design check on its nominal run.
struct Verdict {
  bool checked = false;  ///< false: the study skipped the check.
  bool pass = false;
  std::string failed;    ///< Failed row names, ';'-separated.
  double h_max_s = NAN;  ///< sampled_h_max.
};

struct StudyResult {
  std::vector<Design> designs;
  std::vector<Verdict> verdicts;              ///< Per design.
  std::vector<RunFigures> nominal;            ///< Per design: the study's configuration as is.
  std::vector<Draw> draws;                    ///< Per Monte Carlo run.
  std::vector<std::vector<RunFigures>> runs;  ///< [design][run].
};

/// Every law × gain combination, laws outermost, then Kp, Kv, Kd, Bd, Md.
std::vector<Design> ExpandDesigns(const Study& study);

/// The draws of runs 0..n−1 from `seed`: run r uses its own generator seeded by (seed, r).
std::vector<Draw> DrawRuns(const Study& study, int runs, std::uint64_t seed);

/// The study's base configuration with `design` and, if given, `draw` applied.
SystemConfig ConfigFor(const Study& study, const Design& design, const Draw* draw);

/// Progress: called from the calling thread with (tasks done, tasks total).
using ProgressFn = std::function<void(size_t done, size_t total)>;

/// Runs everything on `threads` (>= 1) threads; deterministic in the results.
StudyResult RunStudy(const Study& study, int runs, std::uint64_t seed, int threads,
                     const ProgressFn& progress = nullptr);

}  // namespace imp::tools
