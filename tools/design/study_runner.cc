#include "design/study_runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <random>
#include <thread>

#include "design/design_table.h"
#include "design/system_design_check.h"
#include "imp/error.h"

namespace imp::tools {
namespace {

double Sample(const Distribution& d, std::mt19937_64& g) {
  switch (d.kind) {
    case Distribution::Kind::kNormal:
      return d.a + d.b * std::normal_distribution<double>(0.0, 1.0)(g);
    case Distribution::Kind::kUniform:
      return d.a + (d.b - d.a) * std::uniform_real_distribution<double>(0.0, 1.0)(g);
    case Distribution::Kind::kFixed:
      break;
  }
  return d.a;
}

// One experiment's figures; `recorder` (if given) collects what the design check needs.
RunFigures Measure(const SystemConfig& c, ConfigurationRunRecorder* recorder) {
  FiguresAccumulator figures(c.h_s, c.joint_io.tau_limit_Nm);
  RunMetrics m;
  try {
    m = RunExperiment(c, c.controller.law, [&](const CycleRecord& r) {
      if (recorder != nullptr) recorder->Add(r);
      figures.Add(r.xi_m, r.x_d_m - r.x_fe_m, r.f_e_N, r.tau_cmd_Nm);
    });
  } catch (const Error&) {
    return RunFigures{};  // the controller refused the gains (33): no run
  }
  return figures.Result(m);
}

Verdict Check(const SystemConfig& c, const ConfigurationRun& run) {
  const std::vector<CheckRow> rows = CheckSystemDesign(c, run);
  Verdict v;
  v.checked = true;
  v.pass = AllPass(rows);
  for (const CheckRow& r : rows) {
    if (!r.pass) v.failed += (v.failed.empty() ? "" : ";") + r.name;
    if (r.name == "sampled_h_max") v.h_max_s = r.value;
  }
  return v;
}

}  // namespace

void FiguresAccumulator::Add(const Vec2& xi_m, const Vec2& x_r_m, const Vec2& f_e_N,
                             const Vec2& tau_cmd_Nm) {
  if (x_r_m.squaredNorm() > 0) xi_ratio_sum_ += xi_m.squaredNorm() / x_r_m.squaredNorm();  // (31)
  f_sq_sum_ += f_e_N.squaredNorm();
  const double ratio = tau_cmd_Nm.cwiseAbs().cwiseQuotient(limit_).maxCoeff();
  tau_ratio_ = std::isfinite(ratio) ? std::max(tau_ratio_, ratio) : INFINITY;
  if (!(ratio <= 1.0)) saturated_s_ += h_s_;
  ++n_;
}

RunFigures FiguresAccumulator::Result(const RunMetrics& m) const {
  RunFigures f;
  f.ran = true;
  f.xi_L2_m = m.xi_L2_m;
  f.xi_dot_L2_m_s = m.xi_dot_L2_m_s;
  f.f_max_N = m.f_max_N;
  f.tau_peak_ratio = tau_ratio_;
  const double f_max_sq = m.f_max_N * m.f_max_N;
  f.J_mean = n_ == 0 ? 0.0 : (xi_ratio_sum_ + (f_max_sq > 0 ? f_sq_sum_ / f_max_sq : 0.0)) / n_;
  f.saturation_s = saturated_s_;
  f.finite = std::isfinite(f.xi_L2_m) && std::isfinite(f.xi_dot_L2_m_s) &&
             std::isfinite(f.f_max_N) && std::isfinite(f.tau_peak_ratio) && std::isfinite(f.J_mean);
  return f;
}

RunFigures MeasureRun(const SystemConfig& c) { return Measure(c, nullptr); }

std::vector<Design> ExpandDesigns(const Study& study) {
  std::vector<Design> designs;
  for (size_t i = 0; i < study.laws.size(); ++i)
    designs.push_back({study.laws[i], study.base.controller.gains, i});
  Mat2 ImpedanceGains::*const members[] = {&ImpedanceGains::Kp, &ImpedanceGains::Kv,
                                           &ImpedanceGains::Kd, &ImpedanceGains::Bd,
                                           &ImpedanceGains::Md};
  for (size_t g = 0; g < std::size(members); ++g) {
    if (study.gains[g].empty()) continue;
    std::vector<Design> next;
    for (const Design& d : designs) {
      for (const Vec2& v : study.gains[g]) {
        Design e = d;
        e.gains.*members[g] = v.asDiagonal();
        next.push_back(e);
      }
    }
    designs = std::move(next);
  }
  return designs;
}

std::vector<Draw> DrawRuns(const Study& study, int runs, std::uint64_t seed) {
  const Uncertainty& u = study.uncertainty;
  const PlantProfile& p = study.base.profile;
  const Wall& wall = study.base.plant.wall;
  std::vector<Draw> draws;
  for (int r = 0; r < runs; ++r) {
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(r)};
    std::mt19937_64 g(seq);
    Draw d{p.coulomb_scale, p.inertia_scale, wall.normal.dot(wall.point_m), p.ft.seed};
    // A fixed order of draws: adding a quantity to a study does not move the others' draws.
    for (int i = 0; i < 2; ++i) {
      const double c = Sample(u.coulomb_scale, g), m = Sample(u.inertia_scale, g);
      if (u.coulomb) d.coulomb_scale(i) = c;
      if (u.inertia) d.inertia_scale(i) = m;
    }
    const double x = Sample(u.wall_x_m, g);
    if (u.wall) d.wall_x_m = x;
    const unsigned s = static_cast<unsigned>(g() & 0xffffffffu);
    if (u.sensor_seed) d.sensor_seed = s;
    ThrowUnless((d.coulomb_scale.array() >= 0).all() && (d.inertia_scale.array() > 0).all(),
                study.path + ": run " + std::to_string(r) +
                    ": a drawn scale is not positive (narrow the distribution)");
    draws.push_back(d);
  }
  return draws;
}

SystemConfig ConfigFor(const Study& study, const Design& design, const Draw* draw) {
  SystemConfig c = study.base;
  c.controller.law = design.law;
  c.controller.gains = design.gains;
  if (draw != nullptr) {
    PlantProfile p = c.profile;
    p.coulomb_scale = draw->coulomb_scale;
    p.inertia_scale = draw->inertia_scale;
    p.ft.seed = draw->sensor_seed;
    Wall wall = c.plant.wall;
    wall.point_m += (draw->wall_x_m - wall.normal.dot(wall.point_m)) * wall.normal;
    c.plant = MakePlantConfig(c.nominal, wall, p, c.plant.tau_limit_Nm, c.plant.substeps);
    c.profile = p;  // what the plant is built from (design/run_files.h writes it out)
  }
  return c;
}

StudyResult RunStudy(const Study& study, int runs, std::uint64_t seed, int threads,
                     const ProgressFn& progress) {
  StudyResult out;
  out.designs = ExpandDesigns(study);
  out.draws = DrawRuns(study, runs, seed);
  const size_t designs = out.designs.size(), n_runs = out.draws.size();
  out.verdicts.resize(designs);
  out.nominal.resize(designs);
  out.runs.assign(designs, std::vector<RunFigures>(n_runs));
  const size_t total = designs * (1 + n_runs);

  // Task i < designs: design i as configured, and its check; beyond: (design, run).
  const auto task = [&](size_t i) {
    if (i < designs) {
      const SystemConfig c = ConfigFor(study, out.designs[i], nullptr);
      ConfigurationRunRecorder recorder(c);
      out.nominal[i] = Measure(c, &recorder);
      if (study.check) out.verdicts[i] = Check(c, recorder.run());
      return;
    }
    const size_t d = (i - designs) / n_runs, r = (i - designs) % n_runs;
    out.runs[d][r] = Measure(ConfigFor(study, out.designs[d], &out.draws[r]), nullptr);
  };

  std::atomic<size_t> next{0};
  std::mutex mutex;
  std::condition_variable finished;
  size_t done = 0;
  std::exception_ptr error;
  const auto worker = [&] {
    for (size_t i = next++; i < total; i = next++) {
      std::exception_ptr failure;
      try {
        task(i);
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      if (failure && !error) error = failure;
      ++done;
      finished.notify_one();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (done < total) {
      if (progress) progress(done, total);
      finished.wait_for(lock, std::chrono::milliseconds(250));
    }
  }
  for (std::thread& t : pool) t.join();
  if (progress) progress(total, total);
  if (error) std::rethrow_exception(error);
  return out;
}

}  // namespace imp::tools
