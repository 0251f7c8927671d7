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

namespace imp::tools {

/// One design of the study: a law and its gains.
struct Design {
  Law law;
  ImpedanceGains gains;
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
