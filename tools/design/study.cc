#include "design/study.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "imp/cli/data_dir.h"
#include "imp/error.h"

namespace imp::tools {
namespace {

// A scalar a (diag(a, a)) or [a, b] (diag(a, b)), positive.
Vec2 LoadGainValue(const ConfigNode& n) {
  const Vec2 v = n.IsSequence() ? n.AsVec2() : Vec2::Constant(n.AsDouble());
  if (!(v.array() > 0).all()) n.Fail("gains must be positive");
  return v;
}

// A list of values, or a grid {from, to, steps} (steps >= 1 values, evenly spaced).
std::vector<Vec2> LoadGainValues(const ConfigNode& n) {
  std::vector<Vec2> values;
  if (n.IsSequence()) {
    if (n.size() == 0) n.Fail("needs at least one value");
    for (size_t i = 0; i < n.size(); ++i) values.push_back(LoadGainValue(n.At(i)));
    return values;
  }
  if (!n.IsMap()) n.Fail("expected a list of values or {from, to, steps}");
  n.AllowOnly({"from", "to", "steps"});
  const Vec2 from = LoadGainValue(n["from"]), to = LoadGainValue(n["to"]);
  const int steps = n["steps"].AsInt();
  if (steps < 1 || steps > 1000) n["steps"].Fail("must be in [1, 1000]");
  for (int i = 0; i < steps; ++i) {
    const double s = steps == 1 ? 0.0 : static_cast<double>(i) / (steps - 1);
    values.push_back(from + s * (to - from));
  }
  return values;
}

Distribution LoadDistribution(const ConfigNode& n) {
  Distribution d;
  if (!n.IsMap()) {
    d.a = n.AsDouble();
    return d;
  }
  n.AllowOnly({"normal", "uniform"});
  if (n.size() != 1) n.Fail("expected one of {normal: [mean, std]}, {uniform: [low, high]}");
  if (const auto normal = n.Find("normal")) {
    const Vec2 v = normal->AsVec2();
    if (v(1) < 0) normal->Fail("std must be >= 0");
    d = {Distribution::Kind::kNormal, v(0), v(1)};
  } else {
    const ConfigNode uniform = n["uniform"];
    const Vec2 v = uniform.AsVec2();
    if (v(1) < v(0)) uniform.Fail("needs low <= high");
    d = {Distribution::Kind::kUniform, v(0), v(1)};
  }
  return d;
}

Uncertainty LoadUncertainty(const ConfigNode& n) {
  n.AllowOnly({"coulomb_scale", "inertia_scale", "wall_x_m", "sensor_seed"});
  Uncertainty u;
  if (const auto c = n.Find("coulomb_scale"))
    u.coulomb = true, u.coulomb_scale = LoadDistribution(*c);
  if (const auto i = n.Find("inertia_scale"))
    u.inertia = true, u.inertia_scale = LoadDistribution(*i);
  if (const auto w = n.Find("wall_x_m")) u.wall = true, u.wall_x_m = LoadDistribution(*w);
  u.sensor_seed = n.GetBool("sensor_seed", false);
  return u;
}

}  // namespace

Study LoadStudy(const std::string& path) {
  const ConfigNode root = ConfigNode::LoadFile(path);
  root.AllowOnly({"config", "profile", "duration_s", "laws", "gains", "uncertain", "check"});
  Study s;
  s.path = path;
  std::string config = cli::DefaultConfigPath();
  if (root.Has("config")) {
    config = root["config"].AsString();
    if (std::filesystem::path(config).is_relative())
      config = (std::filesystem::path(path).parent_path() / config).string();
    if (!std::filesystem::is_regular_file(config)) root["config"].Fail("no such file: " + config);
  }
  s.base = LoadSystemConfig(config, root.GetString("profile", ""));
  if (root.Has("duration_s")) {
    s.base.duration_s = root["duration_s"].AsDouble();
    if (s.base.duration_s < s.base.h_s || s.base.duration_s > 3600)
      root["duration_s"].Fail("must be in [h, 3600] s");
  }
  const ConfigNode laws = root["laws"];
  if (!laws.IsSequence() || laws.size() == 0) laws.Fail("expected a list of laws");
  for (size_t i = 0; i < laws.size(); ++i) s.laws.push_back(LoadLaw(laws.At(i)));
  // The entries as written, for the files of imp_run --study (design/run_files.h).
  const YAML::Node raw = YAML::LoadFile(path)["laws"];
  for (size_t i = 0; i < laws.size(); ++i) {
    YAML::Emitter e;
    e << YAML::Flow << raw[i];
    s.law_yaml.push_back(e.c_str());
  }
  s.gains.resize(std::size(kGainNames));
  if (const auto g = root.Find("gains")) {
    g->AllowOnly({"Kp", "Kv", "Kd", "Bd", "Md"});
    for (size_t i = 0; i < std::size(kGainNames); ++i)
      if (const auto v = g->Find(kGainNames[i])) s.gains[i] = LoadGainValues(*v);
  }
  if (const auto u = root.Find("uncertain")) s.uncertainty = LoadUncertainty(*u);
  const Uncertainty& u = s.uncertainty;
  s.has_uncertainty = u.coulomb || u.inertia || u.wall || u.sensor_seed;
  s.check = root.GetBool("check", true);
  return s;
}

}  // namespace imp::tools
