// libFuzzer harness: the simulated hardware's raw I/O as its consumers check it — ActuatorCommand
// taken by the plant, PlantJoints by joint_io's encoder device, PlantWrench by force_sensor —
// with arbitrary message content (NaN/Inf/huge values) interleaved in one stream.
//
// Invariants: a refused ActuatorCommand never reaches the arm and the arm's state stays finite
// under any accepted one (the amplifiers saturate to Table 1); an accepted PlantJoints yields a
// finite JointSample and a refused one never enters the velocity filter; force_sensor's output
// wrench is always finite, flagged out of range whenever the reading was not finite or beyond
// Table 2. Input: one byte of options (velocity filter, bias samples), then Sample records.

#include <cmath>
#include <cstdint>

#include "experiment/system_config.h"
#include "force_sensor/force_sensor.h"
#include "fuzz_support.h"
#include "joint_io/joint_io.h"
#include "plant/plant.h"
#include "wire/convert.h"
#include "wire/inbound.h"

namespace {

using namespace imp;

const SystemConfig& Shipped() {
  static const SystemConfig c = LoadSystemConfig(IMP_DEFAULT_CONFIG);
  return c;
}

#pragma pack(push, 1)
struct Sample {
  std::uint8_t kind;          ///< 0: ActuatorCommand, 1: PlantJoints, 2: PlantWrench
  std::uint8_t has_velocity;  ///< PlantJoints.has_velocity
  std::uint8_t pad[6];
  double v[6];  ///< tau_Nm[2] | q_rad[2], qd_rad_s[2] | raw[6]
};
#pragma pack(pop)

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const SystemConfig& c = Shipped();
  JointIoConfig jc = c.joint_io;
  jc.velocity_cutoff_hz = (data[0] & 1) ? 50.0 : 0.0;  // with the filter, NaN would stick
  JointIo joint_io(jc);
  ForceSensorConfig fc = c.force_sensor;
  fc.bias_samples = (data[0] >> 1) % 4;
  ForceSensorProcessor sensor(fc);
  const JointReference start = c.trajectory.Evaluate(0.0);
  PlantConfig pc = c.plant;
  pc.substeps = 2;  // the checks, not RK4's accuracy, are under test: 10x more executions
  Plant plant(pc, start.q_rad, start.qd_rad_s);
  Vec2 tau = Vec2::Zero();
  double t = 0;
  const std::uint8_t* p = data + 1;
  Sample r;
  while (fuzz::NextRecord(&p, data + size, &r)) {
    switch (r.kind % 3) {
      case 0: {  // ActuatorCommand → the plant (sim/plant_main.cc)
        msg::ActuatorCommand a;
        a.tau_Nm = {r.v[0], r.v[1]};
        const bool finite = std::isfinite(a.tau_Nm[0]) && std::isfinite(a.tau_Nm[1]);
        fuzz::Check(wire::ValidActuatorCommand(a) == finite, "ActuatorCommand check is wrong");
        if (wire::ValidActuatorCommand(a)) tau = wire::ToVec2(a.tau_Nm);
        plant.Step(tau, c.h_s);
        fuzz::Check(plant.q().allFinite() && plant.qd().allFinite(), "plant state not finite");
        break;
      }
      case 1: {  // PlantJoints → joint_io's device (joint_io/plant_device.cc, main.cc)
        msg::PlantJoints m;
        m.t_s = t;
        m.q_rad = {r.v[0], r.v[1]};
        m.has_velocity = r.has_velocity != 0;
        m.qd_rad_s = {r.v[2], r.v[3]};
        const auto small = [](double x) { return std::abs(x) <= 1.0; };
        const bool plausible = small(m.q_rad[0]) && small(m.q_rad[1]) &&
                               (!m.has_velocity || (small(m.qd_rad_s[0]) && small(m.qd_rad_s[1])));
        if (!wire::ValidPlantJoints(m)) {
          fuzz::Check(!plausible, "a plausible PlantJoints was refused");
          break;  // never used
        }
        const JointSample s = joint_io.Read(t, wire::FromMessage(m));
        fuzz::Check(s.q_rad.allFinite() && s.qd_rad_s.allFinite(), "JointSample not finite");
        t += c.h_s;
        break;
      }
      default: {  // PlantWrench → force_sensor (force_sensor/main.cc)
        msg::PlantWrench m;
        for (int i = 0; i < 6; ++i) m.raw[i] = r.v[i];
        const Vec6 raw = wire::FromMessage(m);
        const WrenchSample s = sensor.Update(raw);
        fuzz::Check(s.wrench.allFinite(), "published wrench not finite");
        const bool in_range = raw.allFinite() && (raw.cwiseAbs().array() <= fc.range.array()).all();
        fuzz::Check(s.in_range == in_range, "in_range flag is wrong");
        break;
      }
    }
  }
  return 0;
}
