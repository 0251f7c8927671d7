// The control cycle allocates no heap memory: global operator new is counted around it.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "force_sensor/force_sensor.h"
#include "impedance_controller/controller_cycle.h"
#include "impedance_controller/impedance_controller.h"
#include "joint_io/joint_io.h"
#include "joint_io/joint_io_cycle.h"
#include "plant/plant.h"
#include "trajectory_generator/trajectory_generator.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace imp {
namespace {

TEST(Allocation, CounterSeesAnAllocation) {
  const long before = g_allocations.load();
  auto* p = new double(1.0);
  EXPECT_EQ(g_allocations.load() - before, 1);
  delete p;
}

TEST(Allocation, ControlCycleAllocatesNothing) {
  const TwoLinkParameters arm;
  const CubicSegment s{0, 10, Vec2(5, -5) * M_PI / 180, Vec2(115, -28) * M_PI / 180};
  const TrajectoryGenerator trajectory(arm, JointTrajectory({s}));
  PlantConfig pc;
  pc.ft.noise_std.setConstant(0.01);
  Plant plant(pc, s.q0_rad, Vec2::Zero());
  JointIo joint_io(JointIoConfig{});
  ForceSensorProcessor sensor(ForceSensorConfig{});
  for (Law law : {ParseLaw("pd"), ParseLaw("tanhd"), ParseLaw("hogan")}) {
    ControllerConfig cc;
    cc.law = law;
    ImpedanceController controller(arm, cc);
    const long before = g_allocations.load();
    for (int k = 0; k < 4000; ++k) {  // the whole task, through contact
      const double t = k * 0.0025;
      const WrenchSample w = sensor.Update(plant.ReadForceTorque());
      const JointSample j = joint_io.Read(t, plant.ReadJoints());
      const ControllerOutput out = controller.Update({j, w.planar_force_N(), trajectory.Update(t)});
      plant.Step(joint_io.Write(out.tau_Nm), 0.0025);
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << LawName(law);
  }
  EXPECT_GT(plant.time_s(), 29.0);
}

// The processes' cycles (checks, safe stop, hold, re-arm included), through the whole task and
// through a stream of faults: refused samples, a safe stop, a re-arm.
TEST(Allocation, ProcessCyclesAllocateNothing) {
  const TwoLinkParameters arm;
  const CubicSegment s{0, 10, Vec2(5, -5) * M_PI / 180, Vec2(115, -28) * M_PI / 180};
  const TrajectoryGenerator trajectory(arm, JointTrajectory({s}));
  Plant plant(PlantConfig{}, s.q0_rad, Vec2::Zero());
  ForceSensorProcessor sensor(ForceSensorConfig{});
  ControllerCycleConfig cc;
  cc.nominal = arm;
  ControllerCycle controller(cc);
  JointIoCycleConfig jc;
  jc.nominal = arm;
  JointIoCycle joint_io(jc, 0);
  const std::string source = "impedance_controller";
  const long before = g_allocations.load();
  for (std::uint64_t k = 0; k < 4000; ++k) {
    const double t = static_cast<double>(k) * 0.0025;
    const WrenchSample w = sensor.Update(plant.ReadForceTorque());
    DeviceSample sample{k, t, plant.ReadJoints(), true};
    const bool faulty = k >= 1000 && k < 1010;  // refused Wrenches, then a safe stop
    const JointIoReadout r = joint_io.Read(sample, t);
    ControllerCycleInput in;
    in.joint_seq = k;
    in.joint = r.joint;
    in.f_sensor_N = faulty ? Vec2(NAN, 0) : w.planar_force_N();
    in.setpoint = trajectory.Update(t);
    in.wrench_age_periods = faulty ? 9.0 : 0.0;
    in.rearm_requested = k == 1100;
    const ControllerCycleOutput out = controller.Update(in);
    JointIoAnswerInput a;
    a.seq = a.device_seq = k;
    a.t_s = t;
    if (out.tau_Nm) a.command = CommandView{k, 0, *out.tau_Nm, &source};
    a.rearm_requested = k == 1100;
    a.liveliness.alive_writers = 1;
    plant.Step(joint_io.Answer(a).tau_Nm, 0.0025);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_FALSE(controller.safe_stopped());  // stopped by the faults, re-armed at k = 1100
}

}  // namespace
}  // namespace imp
