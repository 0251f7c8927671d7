// libFuzzer harness: the controller's InputGuard on JointState, Wrench and CartesianSetpoint,
// cycle by cycle as impedance_controller's main loop runs it: the three messages (any content,
// incl. NaN/Inf/huge values and sequence numbers going backwards) → CheckInputs → the law
// (eq. 14 with (23), (24) or (25)) → CheckOutcome → JointCommand torque or the safe hold.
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
#include "imp/safe_hold.h"
#include "impedance_controller/controller_messages.h"
#include "impedance_controller/impedance_controller.h"
#include "impedance_controller/input_guard.h"
#include "wire/convert.h"

namespace {

using namespace imp;
namespace tp = imp::transport;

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
  c.controller.law = static_cast<Law>(data[0] % 3);
  ImpedanceController controller(c.nominal, c.controller);
  InputGuard guard(c.controller.guard);
  const Vec2 limit = c.joint_io.tau_limit_Nm;
  std::uint64_t seq = 1000;
  bool have_seq = false;
  std::uint64_t last_accepted_seq = 0;
  bool all_plausible = true;  // the force filter remembers: once implausible, always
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
    const bool rearm = r.rearm == 1;
    const bool plausible = Plausible(r);

    // As the controller's cycle builds them (components/impedance_controller/main.cc).
    const JointSample joint = wire::FromMessage(js);
    const TaskReference reference = wire::FromMessage(sp);
    CycleInputs ci = wire::ToCycleInputs(js, w, sp);
    ci.wrench_age_periods = r.wrench_age_periods;
    ci.setpoint_age_periods = r.setpoint_age_periods;
    const InputEvent e = guard.CheckInputs(ci);
    const bool backwards = have_seq && js.header.seq < last_accepted_seq;
    const bool invalid = !AllFinite(js) || backwards || !ci.f_sensor_N.allFinite() ||
                         !reference.x_d_m.allFinite() || !reference.xd_d_m_s.allFinite() ||
                         !reference.xdd_d_m_s2.allFinite();
    const bool refused = e == InputEvent::kInvalidJointState || e == InputEvent::kInvalidWrench ||
                         e == InputEvent::kInvalidSetpoint;
    fuzz::Check(!invalid || refused, "an invalid sample passed the input checks");
    if (AllFinite(js) && !backwards) {
      have_seq = true;
      last_accepted_seq = js.header.seq;
    }
    if (refused) {  // never used: no command this cycle
      guard.Record(e);
      continue;
    }
    all_plausible = all_plausible && plausible;
    const ControllerOutput out = controller.Update({joint, ci.f_sensor_N, reference});
    const InputEvent outcome =
        e != InputEvent::kNone ? e : guard.CheckOutcome(out.f_e_N, out.error.xi, out.near_singular);
    const bool was_safe = guard.safe_stopped();
    if (rearm && was_safe) guard.Rearm();
    const bool safe = guard.Record(outcome);
    if (was_safe && !rearm) fuzz::Check(safe, "resumed after a safe stop without re-arm");
    if (safe) {
      const Vec2 hold = SafeHoldTorque(c.nominal, c.joint_io.safety.damping_Nms_rad, limit,
                                       joint.q_rad, joint.qd_rad_s);
      fuzz::Check(hold.allFinite() && (hold.cwiseAbs().array() <= limit.array()).all(),
                  "safe hold not finite or beyond Table 1");
    } else if (all_plausible) {
      fuzz::Check(out.tau_Nm.allFinite(), "non-finite torque for plausible inputs");
    }
  }
  return 0;
}
