#include "experiment/system_config.h"

#include <cmath>

#include "imp/arm_config.h"
#include "imp/error.h"

namespace imp {
namespace {

// Longest task: the scorer keeps every ControllerState of a run (1.44 million at h = 2.5 ms).
constexpr double kMaxDuration_s = 3600.0;

std::string DirectoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string ResolveProfile(const std::string& value, const std::string& config_path,
                           const std::string& profiles_dir) {
  if (value.find('/') != std::string::npos || EndsWith(value, ".yaml")) {
    return value.front() == '/' ? value : DirectoryOf(config_path) + "/" + value;
  }
  return profiles_dir + "/" + value + ".yaml";
}

std::string ProfileName(const std::string& file) {
  std::string name = file.substr(file.find_last_of('/') + 1);
  if (EndsWith(name, ".yaml")) name.resize(name.size() - 5);
  return name;
}

Wall LoadWallGeometry(const ConfigNode& n) {
  n.AllowOnly({"point_m", "normal", "k_e_N_m", "slip_velocity_m_s"});
  Wall w;
  w.point_m = n.GetVec2("point_m", w.point_m);
  w.normal = n.GetVec2("normal", w.normal);
  w.k_e_N_m = n.GetDouble("k_e_N_m", w.k_e_N_m);
  w.slip_velocity_m_s = n.GetDouble("slip_velocity_m_s", w.slip_velocity_m_s);
  w.normal.stableNormalize();  // no overflow for huge components
  if (!w.normal.allFinite() || std::abs(w.normal.norm() - 1.0) > 1e-12) {
    n["normal"].Fail("must be a non-zero vector");
  }
  if (w.k_e_N_m <= 0) n["k_e_N_m"].Fail("must be positive");
  if (w.slip_velocity_m_s <= 0) n["slip_velocity_m_s"].Fail("must be positive");
  return w;
}

}  // namespace

SystemConfig LoadSystemConfig(const std::string& path, const std::string& profile_override,
                              const std::string& law_override, const std::string& profiles_dir) {
  const ConfigNode root = ConfigNode::LoadFile(path);
  root.AllowOnly(
      {"robot", "timing", "trajectory", "controller", "joint_io", "force_sensor", "plant"});
  SystemConfig c;
  c.source = path;
  if (root.Has("robot")) c.nominal = LoadTwoLinkParameters(root["robot"]);

  const ConfigNode timing = root["timing"];
  timing.AllowOnly({"h_s", "duration_s"});
  c.h_s = timing["h_s"].AsDouble();
  if (c.h_s < 1e-5 || c.h_s > 0.1) timing["h_s"].Fail("must be in [1e-5, 0.1] s");
  c.duration_s = timing["duration_s"].AsDouble();
  if (c.duration_s <= 0 || c.duration_s > kMaxDuration_s) {
    timing["duration_s"].Fail("must be in (0, 3600] s");
  }

  c.trajectory = LoadTrajectory(root["trajectory"]);
  c.controller = LoadControllerConfig(root["controller"], c.h_s, law_override);
  c.joint_io = root.Has("joint_io") ? LoadJointIoConfig(root["joint_io"], c.h_s) : JointIoConfig{};
  c.joint_io.h_s = c.h_s;
  if (root.Has("force_sensor")) c.force_sensor = LoadForceSensorConfig(root["force_sensor"]);

  const ConfigNode plant = root["plant"];
  plant.AllowOnly({"profile", "substeps", "wall", "initial_offset_deg"});
  c.initial_offset_rad = plant.GetVec2("initial_offset_deg", Vec2::Zero()) * (M_PI / 180.0);
  const int substeps = plant.GetInt("substeps", 20);
  if (substeps < 1 || substeps > 10000) plant["substeps"].Fail("must be in [1, 10000]");
  const Wall wall = plant.Has("wall") ? LoadWallGeometry(plant["wall"]) : Wall{};
  const std::string profile_value =
      profile_override.empty() ? plant["profile"].AsString() : profile_override;
  const std::string profile_file = ResolveProfile(profile_value, path, profiles_dir);
  c.profile = LoadPlantProfile(ConfigNode::LoadFile(profile_file), ProfileName(profile_file));
  c.plant = MakePlantConfig(c.nominal, wall, c.profile, c.joint_io.tau_limit_Nm, substeps);
  return c;
}

}  // namespace imp
