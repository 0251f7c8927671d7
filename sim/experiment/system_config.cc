#include "experiment/system_config.h"

#include <cmath>

#include "force_sensor/process_config.h"
#include "imp/config_range.h"
#include "imp/error.h"
#include "imp/system_file.h"
#include "impedance_controller/process_config.h"
#include "joint_io/process_config.h"
#include "trajectory_generator/process_config.h"

namespace imp {
namespace {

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
  CheckRange(n, "point_m", w.point_m, {-10, 10, "m"});
  CheckRange(n, "k_e_N_m", w.k_e_N_m, {0, 1e8, "N/m"});
  CheckRange(n, "slip_velocity_m_s", w.slip_velocity_m_s, {0, 10, "m/s"});
  return w;
}

}  // namespace

SystemConfig LoadSystemConfig(const std::string& path, const std::string& profile_override,
                              const std::string& law_override, const std::string& profiles_dir) {
  return LoadSystemConfig(SystemFile::Load(path), profile_override, law_override, profiles_dir);
}

SystemConfig LoadSystemConfig(const SystemFile& file, const std::string& profile_override,
                              const std::string& law_override, const std::string& profiles_dir) {
  const std::string& path = file.path();
  SystemConfig c;
  c.source = path;
  c.nominal = file.LoadRobot();
  c.h_s = file.timing().h_s;
  c.duration_s = file.timing().duration_s;
  c.trajectory = LoadTrajectory(file);
  c.controller = LoadControllerConfig(file, law_override);
  c.joint_io = LoadJointIoConfig(file);
  c.force_sensor = LoadForceSensorConfig(file);
  // The device keys too: whoever loads the whole system refuses a bad value in any section.
  // The in-process reproduction always reads the plant's sensor directly.
  LoadFtDeviceConfig(file, "");

  const ConfigNode plant = file.root()["plant"];
  // command_watchdog_s is the plant process's own (sim/plant_main.cc).
  plant.AllowOnly({"profile", "substeps", "wall", "initial_offset_deg", "command_watchdog_s"});
  c.initial_offset_rad = plant.GetVec2("initial_offset_deg", Vec2::Zero()) * (M_PI / 180.0);
  const int substeps = plant.GetInt("substeps", 20);
  if (substeps < 1 || substeps > 10000) plant["substeps"].Fail("must be in [1, 10000]");
  CheckRange(plant, "initial_offset_deg", Vec2(c.initial_offset_rad * (180.0 / M_PI)),
             {-180, 180, "deg"});
  const Wall wall = plant.Has("wall") ? LoadWallGeometry(plant["wall"]) : Wall{};
  const std::string profile_value =
      profile_override.empty() ? plant["profile"].AsString() : profile_override;
  const std::string profile_file = ResolveProfile(profile_value, path, profiles_dir);
  c.profile = LoadPlantProfile(ConfigNode::LoadFile(profile_file), ProfileName(profile_file));
  c.plant = MakePlantConfig(c.nominal, wall, c.profile, c.joint_io.tau_limit_Nm, substeps);
  return c;
}

}  // namespace imp
