#include "plant/profile.h"

#include <cmath>

#include "imp/config_range.h"

namespace imp {
namespace {

Vec6 GetVec6(const ConfigNode& n, const std::string& key, const Vec6& fallback) {
  if (!n.Has(key)) return fallback;
  const ConfigNode v = n[key];
  if (!v.IsSequence() || v.size() != 6) v.Fail("expected 6 numbers (fx, fy, fz, tx, ty, tz)");
  Vec6 out;
  for (int i = 0; i < 6; ++i) out(i) = v.At(i).AsDouble();
  return out;
}

void RequirePositive(const ConfigNode& n, const char* key, const Vec2& v) {
  if (!(v.array() > 0).all()) n[key].Fail("scale factors must be positive");
}

// After the loader's own checks: the sensor and wall models of a real rig, generously.
void CheckProfileRanges(const ConfigNode& n, const PlantProfile& p) {
  CheckRange(n, "payload_kg", p.payload_kg, {0, 100, "kg"});
  CheckRange(n, "inertia_scale", p.inertia_scale, {0, 10, "x nominal"});
  CheckRange(n, "coulomb_scale", p.coulomb_scale, {0, 10, "x nominal"});
  CheckRange(n, "viscous_scale", p.viscous_scale, {0, 10, "x nominal"});
  CheckRange(n, "coulomb_epsilon_rad_s", p.coulomb_epsilon_rad_s, {0, 100, "rad/s"});
  if (const auto e = n.Find("encoder")) {
    CheckRange(*e, "counts_per_rev", p.encoder.counts_per_rev, {0, 1e9, "counts/rev"});
  }
  if (const auto f = n.Find("ft")) {
    CheckRange(*f, "noise_std", p.ft.noise_std, {0, 1000, "N or N·m"});
    CheckRange(*f, "offset", p.ft.offset, {-1000, 1000, "N or N·m"});
  }
  if (const auto w = n.Find("wall")) {
    CheckRange(*w, "mu", p.wall_mu, {0, 10, ""});
    CheckRange(*w, "damping_Ns_m", p.wall_damping_Ns_m, {0, 1e6, "N·s/m"});
  }
}

}  // namespace

PlantProfile LoadPlantProfile(const ConfigNode& n, const std::string& name) {
  n.AllowOnly({"description", "payload_kg", "inertia_scale", "coulomb_scale", "viscous_scale",
               "coulomb_epsilon_rad_s", "encoder", "ft", "wall"});
  PlantProfile p;
  p.name = name;
  p.payload_kg = n.GetDouble("payload_kg", 0.0);
  if (p.payload_kg < 0) n["payload_kg"].Fail("must be >= 0");
  p.inertia_scale = n.GetVec2("inertia_scale", p.inertia_scale);
  p.coulomb_scale = n.GetVec2("coulomb_scale", p.coulomb_scale);
  p.viscous_scale = n.GetVec2("viscous_scale", p.viscous_scale);
  if (n.Has("inertia_scale")) RequirePositive(n, "inertia_scale", p.inertia_scale);
  if (n.Has("coulomb_scale")) RequirePositive(n, "coulomb_scale", p.coulomb_scale);
  if (n.Has("viscous_scale")) RequirePositive(n, "viscous_scale", p.viscous_scale);
  p.coulomb_epsilon_rad_s = n.GetDouble("coulomb_epsilon_rad_s", 0.0);
  if (p.coulomb_epsilon_rad_s < 0) n["coulomb_epsilon_rad_s"].Fail("must be >= 0 (0: nominal)");
  if (auto e = n.Find("encoder")) {
    e->AllowOnly({"counts_per_rev", "reports_velocity"});
    p.encoder.counts_per_rev = e->GetDouble("counts_per_rev", 0.0);
    p.encoder.reports_velocity = e->GetBool("reports_velocity", true);
    if (p.encoder.counts_per_rev < 0) (*e)["counts_per_rev"].Fail("must be >= 0");
  }
  if (auto f = n.Find("ft")) {
    f->AllowOnly({"noise_std", "offset", "seed"});
    p.ft.noise_std = GetVec6(*f, "noise_std", p.ft.noise_std);
    p.ft.offset = GetVec6(*f, "offset", p.ft.offset);
    p.ft.seed = 1;
    if (const auto seed = f->Find("seed")) {  // any 32-bit seed (imp_run --study draws them)
      const double v = seed->AsDouble();
      if (v < 0 || v > 4294967295.0 || v != std::floor(v))
        seed->Fail("must be an integer in [0, 4294967295]");
      p.ft.seed = static_cast<unsigned>(v);
    }
    if ((p.ft.noise_std.array() < 0).any()) (*f)["noise_std"].Fail("must be >= 0");
  }
  if (auto w = n.Find("wall")) {
    w->AllowOnly({"mu", "damping_Ns_m"});
    p.wall_mu = w->GetDouble("mu", 0.0);
    p.wall_damping_Ns_m = w->GetDouble("damping_Ns_m", 0.0);
    if (p.wall_mu < 0) (*w)["mu"].Fail("must be >= 0");
    if (p.wall_damping_Ns_m < 0) (*w)["damping_Ns_m"].Fail("must be >= 0");
  }
  CheckProfileRanges(n, p);
  return p;
}

PlantConfig MakePlantConfig(const TwoLinkParameters& nominal, const Wall& wall_geometry,
                            const PlantProfile& profile, const Vec2& tau_limit_Nm, int substeps) {
  PlantConfig c;
  c.arm = nominal;
  c.arm.I1_kgm2 *= profile.inertia_scale(0);
  c.arm.I2_kgm2 *= profile.inertia_scale(1);
  c.arm.fc_Nm = nominal.fc_Nm.cwiseProduct(profile.coulomb_scale);
  c.arm.fv_Nms_rad = nominal.fv_Nms_rad.cwiseProduct(profile.viscous_scale);
  if (profile.coulomb_epsilon_rad_s > 0)
    c.arm.coulomb_epsilon_rad_s = profile.coulomb_epsilon_rad_s;
  c.arm = WithTipPayload(c.arm, profile.payload_kg);
  c.wall = wall_geometry;
  c.wall.mu = profile.wall_mu;
  c.wall.b_e_Ns_m = profile.wall_damping_Ns_m;
  c.tau_limit_Nm = tau_limit_Nm;
  c.substeps = substeps;
  c.encoder = profile.encoder;
  c.ft = profile.ft;
  return c;
}

}  // namespace imp
