#include "design/run_files.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "imp/error.h"

namespace imp::tools {
namespace {

std::string Num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

template <class V>
std::string List(const V& v) {
  std::string s = "[";
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + Num(v(i));
  return s + "]";
}

// A gain as the configuration writes it: [a, b] for diag(a, b), else [[a, b], [c, d]].
YAML::Node GainNode(const Mat2& g) {
  if (g(0, 1) == 0 && g(1, 0) == 0) return YAML::Load(List(Vec2(g.diagonal())));
  return YAML::Load("[" + List(Vec2(g.row(0))) + ", " + List(Vec2(g.row(1))) + "]");
}

void Write(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw Error(path + ": cannot write");
}

}  // namespace

std::string PlantProfileYaml(const PlantProfile& p) {
  std::ostringstream s;
  s << "description: " << p.name << " with the draws of one Monte Carlo run (imp_run --study)\n"
    << "payload_kg: " << Num(p.payload_kg) << "\n"
    << "inertia_scale: " << List(p.inertia_scale) << "\n"
    << "coulomb_scale: " << List(p.coulomb_scale) << "\n"
    << "viscous_scale: " << List(p.viscous_scale) << "\n"
    << "coulomb_epsilon_rad_s: " << Num(p.coulomb_epsilon_rad_s) << "\n"
    << "encoder: {counts_per_rev: " << Num(p.encoder.counts_per_rev)
    << ", reports_velocity: " << (p.encoder.reports_velocity ? "true" : "false") << "}\n"
    << "ft:\n  noise_std: " << List(p.ft.noise_std) << "\n  offset: " << List(p.ft.offset)
    << "\n  seed: " << p.ft.seed << "\n"
    << "wall: {mu: " << Num(p.wall_mu) << ", damping_Ns_m: " << Num(p.wall_damping_Ns_m) << "}\n";
  return s.str();
}

RunFiles WriteRunFiles(const Study& study, const Design& design, const Draw& draw, int run,
                       const std::string& dir) {
  const SystemConfig c = ConfigFor(study, design, &draw);
  char stem[32];
  std::snprintf(stem, sizeof stem, "_run%03d.yaml", run);
  RunFiles files;
  files.profile = std::filesystem::absolute(dir + "/" + c.profile.name + stem).string();
  files.config = std::filesystem::absolute(dir + "/config.yaml").string();
  Write(files.profile, PlantProfileYaml(c.profile));

  YAML::Node root = YAML::LoadFile(study.base.source);
  root["timing"]["duration_s"] = YAML::Load(Num(c.duration_s));
  YAML::Node controller = root["controller"];
  controller["law"] = YAML::Load(study.law_yaml.at(design.law_index));
  const std::pair<const char*, const Mat2*> gains[] = {{"Kp", &c.controller.gains.Kp},
                                                       {"Kv", &c.controller.gains.Kv},
                                                       {"Kd", &c.controller.gains.Kd},
                                                       {"Bd", &c.controller.gains.Bd},
                                                       {"Md", &c.controller.gains.Md}};
  for (const auto& [name, g] : gains) controller["gains"][name] = GainNode(*g);
  YAML::Node plant = root["plant"];
  plant["profile"] = files.profile;
  plant["wall"]["point_m"] = YAML::Load(List(c.plant.wall.point_m));
  YAML::Emitter out;
  out << root;
  Write(files.config, std::string("# ") + study.path + ", run " + std::to_string(run) + ", " +
                          design.law.name + " (written by imp_run --study)\n" + out.c_str() + "\n");
  return files;
}

}  // namespace imp::tools
