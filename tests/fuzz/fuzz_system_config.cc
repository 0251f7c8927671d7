// libFuzzer harness: the whole system configuration as every process loads it (LoadSystemConfig:
// ConfigNode, robot, timing, trajectory, controller with the eq. 33 check, joint_io, force_sensor,
// plant and its profile file), as written or with a --law override.
//
// Invariants: a refused configuration throws imp::Error with "file:line:col: " (never another
// exception, never a crash); an accepted one builds every step object of every process without
// an error — a process that loaded it never fails later, after it has joined DDS.

#include <cstdint>
#include <string>

#include "experiment/system_config.h"
#include "fuzz_support.h"
#include "imp/error.h"
#include "impedance_controller/impedance_controller.h"
#include "impedance_controller/input_guard.h"
#include "joint_io/safety_monitor.h"
#include "plant/plant.h"
#include "trajectory_generator/trajectory_generator.h"

namespace {

using namespace imp;

// Everything the five processes construct from an accepted configuration.
void BuildEverything(const SystemConfig& c) {
  JointIo joint_io(c.joint_io);
  SafetyMonitor safety(c.joint_io.safety, c.nominal, c.joint_io.tau_limit_Nm, c.h_s);
  ImpedanceController controller(c.nominal, c.controller);
  InputGuard guard(c.controller.guard);
  TrajectoryGenerator generator(c.nominal, c.trajectory);
  ForceSensorProcessor sensor(c.force_sensor);
  const JointReference start = c.trajectory.Evaluate(0.0);
  Plant plant(c.plant, start.q_rad + c.initial_offset_rad, start.qd_rad_s);
  (void)generator.Update(0.0);
}

void LoadAndBuild(const std::string& path, const std::string& law) {
  SystemConfig c;
  try {
    c = LoadSystemConfig(path, "", law);
  } catch (const Error& e) {
    fuzz::Check(fuzz::IsLocatedConfigError(e.what()),
                std::string("error without file:line:col: ") + e.what());
    return;
  }  // any other exception escapes: libFuzzer reports it as a crash
  try {
    BuildEverything(c);
  } catch (const Error& e) {
    fuzz::Check(false, std::string("accepted configuration fails at start-up: ") + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::WriteTempFile(data, size, "_system.yaml");
  // One law per input (chosen by its length): as written, or as --law pd, tanhd or hogan.
  const char* const laws[] = {"", "pd", "tanhd", "hogan"};
  LoadAndBuild(path, laws[size % 4]);
  return 0;
}
