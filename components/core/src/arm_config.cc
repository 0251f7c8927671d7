#include "imp/arm_config.h"

#include "imp/config_range.h"

namespace imp {

TwoLinkParameters LoadTwoLinkParameters(const ConfigNode& n) {
  n.AllowOnly({"m1_kg", "m2_kg", "lc1_m", "lc2_m", "I1_kgm2", "I2_kgm2", "l1_m", "l2_m", "g_m_s2",
               "fv_Nms_rad", "fc_Nm", "coulomb_epsilon_rad_s"});
  TwoLinkParameters p;
  p.m1_kg = n.GetDouble("m1_kg", p.m1_kg);
  p.m2_kg = n.GetDouble("m2_kg", p.m2_kg);
  p.lc1_m = n.GetDouble("lc1_m", p.lc1_m);
  p.lc2_m = n.GetDouble("lc2_m", p.lc2_m);
  p.I1_kgm2 = n.GetDouble("I1_kgm2", p.I1_kgm2);
  p.I2_kgm2 = n.GetDouble("I2_kgm2", p.I2_kgm2);
  p.l1_m = n.GetDouble("l1_m", p.l1_m);
  p.l2_m = n.GetDouble("l2_m", p.l2_m);
  p.g_m_s2 = n.GetDouble("g_m_s2", p.g_m_s2);
  p.fv_Nms_rad = n.GetVec2("fv_Nms_rad", p.fv_Nms_rad);
  p.fc_Nm = n.GetVec2("fc_Nm", p.fc_Nm);
  p.coulomb_epsilon_rad_s = n.GetDouble("coulomb_epsilon_rad_s", p.coulomb_epsilon_rad_s);
  // Reported at the offending key's own line ("file:line:col: robot.m1_kg: reason").
  const InvalidParameter bad = FindInvalidParameter(p);
  if (bad.field != nullptr) {
    if (n.Has(bad.field)) n[bad.field].Fail(bad.reason);
    n.Fail(std::string(bad.field) + ": " + bad.reason);
  }
  // A bench-top arm, generously: beyond these the numbers describe no such robot.
  CheckRange(n, "m1_kg", p.m1_kg, {0, 1000, "kg"});
  CheckRange(n, "m2_kg", p.m2_kg, {0, 1000, "kg"});
  CheckRange(n, "lc1_m", p.lc1_m, {0, 10, "m"});
  CheckRange(n, "lc2_m", p.lc2_m, {0, 10, "m"});
  CheckRange(n, "I1_kgm2", p.I1_kgm2, {0, 1000, "kg·m²"});
  CheckRange(n, "I2_kgm2", p.I2_kgm2, {0, 1000, "kg·m²"});
  CheckRange(n, "l1_m", p.l1_m, {0, 10, "m"});
  CheckRange(n, "l2_m", p.l2_m, {0, 10, "m"});
  CheckRange(n, "g_m_s2", p.g_m_s2, {0, 100, "m/s²"});
  CheckRange(n, "fv_Nms_rad", p.fv_Nms_rad, {0, 1000, "N·m·s/rad"});
  CheckRange(n, "fc_Nm", p.fc_Nm, {0, 1000, "N·m"});
  CheckRange(n, "coulomb_epsilon_rad_s", p.coulomb_epsilon_rad_s, {0, 100, "rad/s"});
  return p;
}

}  // namespace imp
