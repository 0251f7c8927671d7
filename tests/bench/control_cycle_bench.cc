// Figures, not tests: the cost of one control cycle (law + filter + inverse dynamics) and of one
// plant period, on this machine.

#include <benchmark/benchmark.h>

#include <cmath>

#include "imp/potential_registry.h"
#include "impedance_controller/controller_cycle.h"
#include "impedance_controller/impedance_controller.h"
#include "plant/plant.h"

namespace imp {
namespace {

// A mid-task state: in motion, in contact, some way from the setpoint.
ControllerCycleInput MidTask() {
  ControllerCycleInput in;
  in.joint.q_rad = Vec2(1.2, -0.3);
  in.joint.qd_rad_s = Vec2(0.2, -0.05);
  in.f_sensor_N = Vec2(3.0, 0.5);
  in.setpoint.x_d_m = Vec2(0.99, -0.4);
  in.setpoint.xd_d_m_s = Vec2(0.05, 0.1);
  in.setpoint.xdd_d_m_s2 = Vec2(0.01, 0.02);
  return in;
}

// Every registered law, by its place in the registry.
int LawCount() { return static_cast<int>(RegisteredLaws().size()); }
Law LawAt(std::int64_t i) { return ParseLaw(RegisteredLaws()[static_cast<std::size_t>(i)].name); }

void BM_ControllerCycle(benchmark::State& state) {
  ControllerConfig c;
  c.law = LawAt(state.range(0));
  const TwoLinkParameters arm;
  ImpedanceController controller(arm, c);
  const ControllerCycleInput mid = MidTask();
  ControllerInput in{mid.joint, mid.f_sensor_N, mid.setpoint};
  for (auto _ : state) {
    in.joint.q_rad(0) += 1e-9;  // defeat constant folding
    benchmark::DoNotOptimize(controller.Update(in));
  }
  state.SetLabel(LawName(c.law));
}
BENCHMARK(BM_ControllerCycle)->DenseRange(0, LawCount() - 1);

// The process's whole cycle: input checks, the law, outcome checks, safe-stop logic.
void BM_ControllerCycleWithChecks(benchmark::State& state) {
  ControllerCycleConfig c;
  c.controller.law = LawAt(state.range(0));
  ControllerCycle cycle(c);
  ControllerCycleInput in = MidTask();
  for (auto _ : state) {
    in.joint.q_rad(0) += 1e-9;  // defeat constant folding
    ++in.joint_seq;
    benchmark::DoNotOptimize(cycle.Update(in));
  }
  state.SetLabel(LawName(c.controller.law));
}
BENCHMARK(BM_ControllerCycleWithChecks)->DenseRange(0, LawCount() - 1);

void BM_PlantPeriod(benchmark::State& state) {
  PlantConfig pc;
  pc.substeps = static_cast<int>(state.range(0));
  Plant plant(pc, Vec2(0.1, -0.1), Vec2::Zero());
  for (auto _ : state) {
    plant.Step(Gravity(pc.arm, plant.q()), 0.0025);
    benchmark::DoNotOptimize(plant.q());
  }
}
BENCHMARK(BM_PlantPeriod)->Arg(20);

}  // namespace
}  // namespace imp

BENCHMARK_MAIN();
