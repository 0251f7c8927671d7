#include "impedance_controller/impedance_controller.h"

#include <cmath>
#include <optional>

#include "imp/config_range.h"
#include "imp/design_check.h"
#include "imp/error.h"
#include "imp/potential_registry.h"

namespace imp {
namespace {

// Table 3's gains are 600, 60, 10, 25 and 2; beyond these ranges the impedance is none a
// manipulator can render (the design check of (33) guards the lower end and definiteness).
void LoadGainRanges(const ConfigNode& g, const ImpedanceGains& gains) {
  CheckRange(g, "Kp", gains.Kp, {0, 1e6, "N/m"});
  CheckRange(g, "Kv", gains.Kv, {0, 1e5, "N·s/m"});
  CheckRange(g, "Kd", gains.Kd, {0, 1e6, "N/m"});
  CheckRange(g, "Bd", gains.Bd, {0, 1e5, "N·s/m"});
  CheckRange(g, "Md", gains.Md, {0, 1e3, "kg"});
}

}  // namespace

Law LoadLaw(const ConfigNode& n) {
  std::optional<ConfigNode> params;
  std::string name;
  if (n.IsMap()) {
    n.AllowOnly({"name", "params"});
    name = n["name"].AsString();
    params = n.Find("params");
  } else {
    name = n.AsString();
  }
  try {
    return MakeLaw(name, params ? &*params : nullptr);
  } catch (const Error& e) {
    if (FindLaw(name) != nullptr) throw;  // a parameter's error, already at its line
    (n.IsMap() ? n["name"] : n).Fail(e.what());
  }
}

ControllerConfig LoadControllerConfig(const ConfigNode& n, double h_s,
                                      const std::string& law_override) {
  n.AllowOnly({"law", "gains", "singularity", "force_in_sensor_frame", "safety"});
  ControllerConfig c;
  c.h_s = h_s;
  if (n.Has("law")) c.law = LoadLaw(n["law"]);
  if (!law_override.empty() && law_override != c.law.name) {
    try {
      c.law = ParseLaw(law_override);  // the registry's default parameters
    } catch (const Error& e) {
      throw Error(std::string("--law: ") + e.what());
    }
  }
  // With an override the gains are checked for the law that will actually run; the error is
  // reported at the offending gain's line when it is written out.
  const auto check = [&](const ConfigNode& at, const std::string& where) {
    const DesignViolation v = FindDesignViolation(c.law, c.gains);
    if (v.gain == nullptr) return;
    const std::string with = law_override.empty() ? "" : " (with --law " + law_override + ")";
    if (at.Has(v.gain)) {
      const bool named = v.problem.rfind(": ", 0) == 0;  // ": lambda_min(Kv) = ..."
      at[v.gain].Fail((named ? v.problem.substr(2) : "value" + v.problem) + with);
    }
    throw Error(where + "." + v.gain + v.problem + with);
  };
  if (n.Has("gains")) {
    const ConfigNode g = n["gains"];
    g.AllowOnly({"Kp", "Kv", "Kd", "Bd", "Md"});
    c.gains.Kp = g.GetMat2("Kp", c.gains.Kp);
    c.gains.Kv = g.GetMat2("Kv", c.gains.Kv);
    c.gains.Kd = g.GetMat2("Kd", c.gains.Kd);
    c.gains.Bd = g.GetMat2("Bd", c.gains.Bd);
    c.gains.Md = g.GetMat2("Md", c.gains.Md);
    check(g, g.Where());
    LoadGainRanges(g, c.gains);
  } else {
    check(n, n.Where() + ": controller.gains (defaults)");
  }
  if (n.Has("singularity")) {
    const ConfigNode s = n["singularity"];
    s.AllowOnly({"sigma_threshold_m", "max_damping_m"});
    c.singularity.sigma_threshold_m = s.GetDouble("sigma_threshold_m", 0.01);
    c.singularity.max_damping_m = s.GetDouble("max_damping_m", 0.05);
    if (c.singularity.sigma_threshold_m <= 0) s["sigma_threshold_m"].Fail("must be positive");
    if (c.singularity.max_damping_m < 0) s["max_damping_m"].Fail("must be >= 0");
    CheckRange(s, "sigma_threshold_m", c.singularity.sigma_threshold_m, {0, 1, "m"});
    CheckRange(s, "max_damping_m", c.singularity.max_damping_m, {0, 1, "m"});
  }
  c.force_in_sensor_frame = n.GetBool("force_in_sensor_frame", c.force_in_sensor_frame);
  if (n.Has("safety")) c.guard = LoadInputGuardConfig(n["safety"]);
  return c;
}

DesignCheckSetup ControllerDesignSetup(const ControllerConfig& c, const TwoLinkParameters& arm) {
  DesignCheckSetup s;
  s.law = c.law;
  s.gains = c.gains;
  s.loop.h_s = c.h_s;
  s.task_radius_m = 2.0 * (arm.l1_m + arm.l2_m);
  return s;
}

void CheckControllerDesign(const ControllerConfig& c, const TwoLinkParameters& arm,
                           const std::string& where) {
  const std::string failed = FailedRows(CheckDesign(ControllerDesignSetup(c, arm)));
  if (!failed.empty()) {
    throw Error(where + ": design check failed (imp_design check shows every row): " + failed);
  }
}

ImpedanceController::ImpedanceController(const TwoLinkParameters& nominal,
                                         const ControllerConfig& config)
    : model_(nominal),
      config_(config),
      filter_(config.gains.Md.diagonal(), config.gains.Bd.diagonal(), config.gains.Kd.diagonal(),
              config.h_s) {
  CheckImpedanceDesign(config.law, config.gains, "controller.gains");
  ValidateParameters(nominal, "controller model");
}

ControllerOutput ImpedanceController::Update(const ControllerInput& in) {
  // Read: model terms at the measured state, contact force in the base frame.
  const Vec2& q = in.joint.q_rad;
  ComputeArmTerms(model_, q, in.joint.qd_rad_s, &terms_);
  const Vec2 f_e =
      config_.force_in_sensor_frame ? Vec2(ToolRotation(q) * in.f_sensor_N) : in.f_sensor_N;
  const FilterOutput fe = filter_.Output(f_e);

  // Update: impedance error (9), (12) and the law's acceleration.
  ControllerOutput out;
  const TaskReference& sp = in.setpoint;
  out.error.x_tilde = sp.x_d_m - terms_.x;
  out.error.xd_tilde = sp.xd_d_m_s - terms_.xd;
  out.error.xi = out.error.x_tilde - fe.x_fe;
  out.error.xi_dot = out.error.xd_tilde - fe.xd_fe;
  const Vec2 a =
      ControlAcceleration(config_.law, config_.gains, out.error, sp.xdd_d_m_s2, fe.xdd_fe, f_e);

  // Write: torque (14) and monitoring terms; then advance the filter with f(k) (46).
  const TorqueResult torque = InverseDynamicsTorque(terms_, a, f_e, config_.singularity);
  out.tau_Nm = torque.tau_Nm;
  out.sigma_min = torque.sigma_min;
  out.near_singular = torque.near_singular;
  out.x_m = terms_.x;
  out.x_d_m = sp.x_d_m;
  out.x_fe_m = fe.x_fe;
  out.f_e_N = f_e;
  out.V = Lyapunov(config_.law, config_.gains, out.error.xi, out.error.xi_dot);
  out.V_dot = LyapunovRate(config_.law, config_.gains, out.error.xi, out.error.xi_dot);
  filter_.Advance(f_e);
  return out;
}

}  // namespace imp
