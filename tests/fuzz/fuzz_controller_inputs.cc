// libFuzzer harness: the controller's cycle (ControllerCycle, as impedance_controller's main
// runs it) on JointState, Wrench and CartesianSetpoint: the three messages (any content, incl.
// NaN/Inf/huge values and sequence numbers going backwards) → input checks → the law (eq. 14
// with (23), (24) or (25)) → outcome checks → JointCommand torque or the safe hold.
//
// Invariants: every non-finite JointState/Wrench/setpoint value and every JointState sequence
// going backwards is refused and never reaches the law; the torque commanded for physically
// plausible inputs is finite; the safe hold is finite and within Table 1; a safe stop is left
// only on re-arm. Input: one byte choosing the law, then Cycle records (make_seeds.py writes a
// stretch of the paper's trajectory, NaN, Inf, huge and backwards samples).

#include <cmath>
#include <cstdint>

#include "experiment/system_config.h"
#include "fuzz_support.h"
#include "imp/potential_registry.h"
#include "impedance_controller/controller_cycle.h"
#include "impedance_controller/controller_messages.h"
#include "wire/convert.h"

namespace {

using namespace imp;

#pragma pack(push, 1)
struct Cycle {
  double q_rad[2], qd_rad_s[2];                 ///< JointState
  double force_N[2];                            ///< Wrench (planar force, sensor frame)
  double x_d_m[2], xd_d_m_s[2], xdd_d_m_s2[2];  ///< CartesianSetpoint
  float wrench_age_periods, setpoint_age_periods;
  std::int8_t seq_step;  ///< JointState seq advances by this (negative: backwards)
  std::uint8_t in_range, rearm, pad;
};
#pragma pack(pop)

const SystemConfig& Shipped() {
  static const SystemConfig c = LoadSystemConfig(IMP_DEFAULT_CONFIG);
  return c;
}

// Within what a running arm, its F/T sensor (Table 2) and the trajectory generator produce.
bool Plausible(const Cycle& r) {
  const auto within = [](const double* v, double bound) {
    return std::abs(v[0]) <= bound && std::abs(v[1]) <= bound;
  };
  return within(r.q_rad, 4) && within(r.qd_rad_s, 20) && within(r.force_N, 130) &&
         within(r.x_d_m, 2) && within(r.xd_d_m_s, 5) && within(r.xdd_d_m_s2, 50);
}

bool AllFinite(const msg::JointState& m) {
  return Vec2(m.q_rad[0], m.q_rad[1]).allFinite() && Vec2(m.qd_rad_s[0], m.qd_rad_s[1]).allFinite();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  SystemConfig c = Shipped();
  c.controller.law = ParseLaw(RegisteredLaws()[data[0] % RegisteredLaws().size()].name);
  const Vec2 limit = c.joint_io.tau_limit_Nm;
  ControllerCycle cycle({c.nominal, c.controller, {limit, c.joint_io.safety.damping_Nms_rad}});
  std::uint64_t seq = 1000;
  bool have_seq = false;
  std::uint64_t last_accepted_seq = 0;
  bool all_plausible = true;   // the force filter remembers: once implausible, always
  bool rearm_pending = false;  // a re-arm seen on a refused sample waits for the next answer
  const std::uint8_t* p = data + 1;
  Cycle r;
  while (fuzz::NextRecord(&p, data + size, &r)) {
    seq += static_cast<std::uint64_t>(static_cast<std::int64_t>(r.seq_step));
    msg::JointState js;
    js.header.seq = seq;
    js.q_rad = {r.q_rad[0], r.q_rad[1]};
    js.qd_rad_s = {r.qd_rad_s[0], r.qd_rad_s[1]};
    msg::Wrench w;
    w.force_N = {r.force_N[0], r.force_N[1], 0.0};
    w.in_range = r.in_range != 0;
    msg::CartesianSetpoint sp;
    sp.x_d_m = {r.x_d_m[0], r.x_d_m[1]};
    sp.xd_d_m_s = {r.xd_d_m_s[0], r.xd_d_m_s[1]};
    sp.xdd_d_m_s2 = {r.xdd_d_m_s2[0], r.xdd_d_m_s2[1]};
    ControllerCycleInput in = wire::ToControllerCycleInput(js, w, sp);
    in.wrench_age_periods = r.wrench_age_periods;
    in.setpoint_age_periods = r.setpoint_age_periods;
    in.rearm_requested = r.rearm == 1;
    rearm_pending = rearm_pending || in.rearm_requested;
    const bool was_safe = cycle.safe_stopped();
    const ControllerCycleOutput out = cycle.Update(in);

    const bool backwards = have_seq && js.header.seq < last_accepted_seq;
    const bool invalid = !AllFinite(js) || backwards || !in.f_sensor_N.allFinite() ||
                         !in.setpoint.x_d_m.allFinite() || !in.setpoint.xd_d_m_s.allFinite() ||
                         !in.setpoint.xdd_d_m_s2.allFinite();
    fuzz::Check(!invalid || !out.tau_Nm, "an invalid sample passed the input checks");
    if (AllFinite(js) && !backwards) {
      have_seq = true;
      last_accepted_seq = js.header.seq;
    }
    if (!out.tau_Nm) continue;  // refused: never used, no command this cycle
    all_plausible = all_plausible && Plausible(r);
    if (was_safe && !rearm_pending) {
      fuzz::Check(out.safe_stopped, "resumed after a safe stop without re-arm");
    }
    rearm_pending = false;
    if (out.safe_stopped) {
      fuzz::Check(
          out.tau_Nm->allFinite() && (out.tau_Nm->cwiseAbs().array() <= limit.array()).all(),
          "safe hold not finite or beyond Table 1");
    } else if (all_plausible) {
      fuzz::Check(out.tau_Nm->allFinite(), "non-finite torque for plausible inputs");
    }
  }
  return 0;
}
