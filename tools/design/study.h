#pragma once
// A design study (imp_design sweep STUDY): which laws and gains to run over the in-process
// simulation, and for Monte Carlo (--runs N) the distributions of the rig's uncertain quantities
// drawn per run. docs/design.md, "imp_design sweep", describes the file.

#include <string>
#include <vector>

#include "experiment/system_config.h"

namespace imp::tools {

/// A distribution of one uncertain scalar: normal(mean, std), uniform[low, high] or a constant.
struct Distribution {
  enum class Kind { kFixed, kNormal, kUniform } kind = Kind::kFixed;
  double a = 0, b = 0;  ///< normal: mean, std; uniform: low, high; fixed: value, unused.
};

/// What is drawn per Monte Carlo run; an absent entry keeps the profile's value.
struct Uncertainty {
  bool coulomb = false, inertia = false, wall = false, sensor_seed = false;
  Distribution coulomb_scale;  ///< True Coulomb friction over nominal, per joint independently.
  Distribution inertia_scale;  ///< True I1, I2 over nominal, per joint independently.
  Distribution wall_x_m;       ///< The wall's position along its normal, x_e (≈ 0.98 m).
};

/// A loaded study: the base system and what varies.
struct Study {
  std::string path;
  SystemConfig base;                     ///< The system file (with its profile) it starts from.
  std::vector<Law> laws;                 ///< At least one.
  std::vector<std::string> law_yaml;     ///< Per law: its entry of `laws:` as YAML (flow style).
  std::vector<std::vector<Vec2>> gains;  ///< Per gain of kGainNames: values (empty: the base's).
  Uncertainty uncertainty;
  bool check = true;  ///< `check:` run imp_design check per design (false: verdict "skipped").
  bool has_uncertainty = false;  ///< `uncertain:` draws at least one quantity.
};

/// Kp, Kv, Kd, Bd, Md: the order of Study::gains and of the CSV columns.
inline constexpr const char* kGainNames[] = {"Kp", "Kv", "Kd", "Bd", "Md"};

/// Reads a study file; every error is an imp::Error "file:line:col: key: reason". A relative
/// `config` path is relative to the study file; `profile` and `duration_s` replace the config's.
Study LoadStudy(const std::string& path);

}  // namespace imp::tools
