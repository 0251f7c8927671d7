// joint_io's whole cycle without DDS, case by case: a valid answer applied (saturated,
// rate-limited), a corrupt device sample, misses and refusals, the safe stop and its hold,
// re-arm only on request, the controller's lost liveliness, a repeated device sample, a lost
// device stream, a fault the device reports (and a re-arm after it: reset, then re-armed or
// refused), conflicting answers.

#include "joint_io/joint_io_cycle.h"

#include <gtest/gtest.h>

#include <cmath>

namespace imp {
namespace {

constexpr double kH = 0.0025;
constexpr std::uint64_t kMs = 1000000;
const std::string kController = "impedance_controller";

JointIoCycleConfig Config() {
  JointIoCycleConfig c;
  c.joint_io.h_s = kH;
  return c;
}

DeviceSample Sample(std::uint64_t seq) {
  DeviceSample s;
  s.seq = seq;
  s.t_s = static_cast<double>(seq) * kH;
  s.reading.q_rad = Vec2(1.2, -0.4);
  return s;
}

CommandView Command(std::uint64_t seq, const Vec2& tau_Nm) {
  return {seq, seq * 2 * kMs, tau_Nm, &kController};
}

// The answer half for device sample `seq` (lockstep: now = 0), with or without a command.
JointIoAnswerInput Answer(std::uint64_t seq, std::optional<CommandView> command) {
  JointIoAnswerInput in;
  in.seq = in.device_seq = seq;
  in.t_s = static_cast<double>(seq) * kH;
  in.stamp_ns = seq * 2 * kMs;
  in.command = command;
  in.liveliness.alive_writers = 1;
  return in;
}

// Read + Answer for device sample `seq`.
JointIoAnswer Cycle(JointIoCycle& cycle, std::uint64_t seq, std::optional<CommandView> command) {
  EXPECT_TRUE(cycle.Read(Sample(seq), static_cast<double>(seq) * kH).valid);
  return cycle.Answer(Answer(seq, command));
}

Vec2 Hold(const JointIoCycleConfig& c, const Vec2& q_rad, const Vec2& qd_rad_s) {
  const SafetyMonitor m(c.joint_io.safety, c.nominal, c.joint_io.tau_limit_Nm, kH);
  return m.SafeTorque(q_rad, qd_rad_s);
}

TEST(JointIoCycle, AValidAnswerIsAppliedAsJointIoWritesIt) {
  const JointIoCycleConfig c = Config();
  JointIoCycle cycle(c, 0);
  JointIo reference(c.joint_io);
  Vec2 last_applied = Vec2::Zero();
  for (std::uint64_t k = 0; k < 4; ++k) {
    const double t = static_cast<double>(k) * kH;
    const JointIoReadout r = cycle.Read(Sample(k), t);
    const JointSample expected = reference.Read(t, Sample(k).reading);
    EXPECT_TRUE(r.valid);
    EXPECT_EQ(r.joint.q_rad, expected.q_rad);
    EXPECT_EQ(r.joint.qd_rad_s, expected.qd_rad_s);
    EXPECT_EQ(r.tau_applied_Nm, last_applied);  // JointState reports the torque last applied
    EXPECT_FALSE(r.safe_stopped);
    const Vec2 tau(10.0 + static_cast<double>(k), 1.0);
    const JointIoAnswer a = cycle.Answer(Answer(k, Command(k, tau)));
    EXPECT_EQ(a.tau_Nm, reference.Write(tau));
    EXPECT_EQ(a.event, SafetyEvent::kNone);
    EXPECT_EQ(a.deadline_missed + a.samples_rejected + a.torque_rate_limited, 0u);
    EXPECT_FALSE(a.latency_us.has_value());  // lockstep: no latency on simulated stamps
    EXPECT_FALSE(a.report_event || a.rearmed || a.stopped);
    last_applied = a.tau_Nm;
  }
}

TEST(JointIoCycle, SaturatesAndRateLimitsTheCommand) {
  JointIoCycleConfig c = Config();
  c.joint_io.safety.max_torque_rate_Nm_s = Vec2(4000, 400);  // 10 / 1 N·m per period
  JointIoCycle cycle(c, 0);
  EXPECT_EQ(Cycle(cycle, 0, Command(0, Vec2(0, 0))).tau_Nm, Vec2(0, 0));
  const JointIoAnswer a = Cycle(cycle, 1, Command(1, Vec2(100, -14)));
  EXPECT_EQ(a.tau_Nm, Vec2(10, -1));
  EXPECT_TRUE(a.rate_limited);
  EXPECT_TRUE(a.report_rate_limit);
  EXPECT_EQ(a.torque_rate_limited, 1u);
  EXPECT_EQ(a.event, SafetyEvent::kNone);  // a counted event, not a fault
  EXPECT_EQ(JointIoRateLimitReport(1, a.tau_Nm),
            "cycle 1: torque rate-limited to (10.00, -1.000) N·m");
}

TEST(JointIoCycle, ACorruptDeviceSampleIsRefusedAndTheLastTorqueHeld) {
  JointIoCycle cycle(Config(), 0);
  const Vec2 applied = Cycle(cycle, 0, Command(0, Vec2(10, 1))).tau_Nm;
  DeviceSample bad = Sample(1);
  bad.valid = false;
  const JointIoReadout r = cycle.Read(bad, kH);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.samples_rejected, 1u);
  EXPECT_TRUE(r.report);
  EXPECT_EQ(r.tau_applied_Nm, applied);
}

TEST(JointIoCycle, BeforeTheFirstAnswerTheArmIsHeldWithoutCountingMisses) {
  const JointIoCycleConfig c = Config();
  JointIoCycle cycle(c, 0);
  const JointIoReadout r = cycle.Read(Sample(0), 0);
  const JointIoAnswer a = cycle.Answer(Answer(0, std::nullopt));
  EXPECT_EQ(a.event, SafetyEvent::kMissed);
  EXPECT_EQ(a.deadline_missed, 0u);  // the contract starts with the controller's first answer
  EXPECT_FALSE(a.report_event || a.stopped);
  EXPECT_EQ(a.tau_Nm, Hold(c, r.joint.q_rad, r.joint.qd_rad_s));
}

TEST(JointIoCycle, OneMissHoldsTheLastTorqueFourInARowStopWithTheSafeHold) {
  const JointIoCycleConfig c = Config();
  JointIoCycle cycle(c, 0);
  const Vec2 applied = Cycle(cycle, 0, Command(0, Vec2(10, 1))).tau_Nm;
  for (std::uint64_t k = 1; k <= 3; ++k) {
    const JointIoAnswer a = Cycle(cycle, k, std::nullopt);
    EXPECT_EQ(a.event, SafetyEvent::kMissed);
    EXPECT_EQ(a.deadline_missed, 1u);
    EXPECT_TRUE(a.report_event);
    EXPECT_EQ(a.tau_Nm, applied);
    EXPECT_FALSE(a.stopped);
  }
  const JointIoReadout r = cycle.Read(Sample(4), 4 * kH);
  const JointIoAnswer a = cycle.Answer(Answer(4, std::nullopt));
  EXPECT_TRUE(a.stopped);
  EXPECT_EQ(a.stop_reason, SafetyEvent::kMissed);
  EXPECT_EQ(a.tau_Nm, Hold(c, r.joint.q_rad, r.joint.qd_rad_s));
  EXPECT_EQ(JointIoSafeStopReason(0.01, 4, a.stop_reason),
            "safe stop at t=0.0100 s (cycle 4): commands missed their deadline");
  // Valid answers do not resume motion; JointState reports the safe stop.
  EXPECT_TRUE(cycle.Read(Sample(5), 5 * kH).safe_stopped);
  const JointIoAnswer held = cycle.Answer(Answer(5, Command(5, Vec2(10, 1))));
  EXPECT_FALSE(held.stopped);
  EXPECT_NE(held.tau_Nm, Vec2(10, 1));
}

TEST(JointIoCycle, ConflictingAnswersAreNeverAppliedAndFourInARowStop) {
  const JointIoCycleConfig c = Config();
  JointIoCycle cycle(c, 0);
  const Vec2 applied = Cycle(cycle, 0, Command(0, Vec2(10, 1))).tau_Nm;
  for (std::uint64_t k = 1; k <= 3; ++k) {
    ASSERT_TRUE(cycle.Read(Sample(k), static_cast<double>(k) * kH).valid);
    JointIoAnswerInput in = Answer(k, std::nullopt);
    in.conflict = k != 2;
    in.late_conflicts = k == 2 ? 1 : 0;  // a second answer to cycle 1 found afterwards
    const JointIoAnswer a = cycle.Answer(in);
    EXPECT_EQ(a.event, SafetyEvent::kConflictingAnswers);
    EXPECT_EQ(a.conflicting_answers, 1u);
    EXPECT_EQ(a.samples_rejected, 0u);
    EXPECT_EQ(a.deadline_missed, 0u);
    EXPECT_EQ(a.tau_Nm, applied) << "neither answer is applied: the last torque is held";
    EXPECT_FALSE(a.stopped);
  }
  // A late conflict refuses even a valid answer of its own cycle.
  const JointIoReadout r = cycle.Read(Sample(4), 4 * kH);
  JointIoAnswerInput in = Answer(4, Command(4, Vec2(-40, 3)));
  in.late_conflicts = 1;
  const JointIoAnswer a = cycle.Answer(in);
  EXPECT_TRUE(a.stopped);
  EXPECT_EQ(a.stop_reason, SafetyEvent::kConflictingAnswers);
  EXPECT_EQ(a.tau_Nm, Hold(c, r.joint.q_rad, r.joint.qd_rad_s));
  EXPECT_EQ(JointIoSafeStopReason(0.01, 4, a.stop_reason),
            "safe stop at t=0.0100 s (cycle 4): conflicting answers (two JointCommands for one "
            "JointState)");
}

TEST(JointIoCycle, ReArmsOnlyOnAnExplicitRequest) {
  JointIoCycle cycle(Config(), 0);
  Cycle(cycle, 0, Command(0, Vec2(10, 1)));
  for (std::uint64_t k = 1; k <= 4; ++k) Cycle(cycle, k, std::nullopt);
  ASSERT_TRUE(cycle.safe_stopped());
  cycle.Read(Sample(5), 5 * kH);
  JointIoAnswerInput in = Answer(5, Command(5, Vec2(10, 1)));
  in.rearm_requested = true;
  const JointIoAnswer a = cycle.Answer(in);
  EXPECT_TRUE(a.rearmed);
  EXPECT_FALSE(cycle.safe_stopped());
  EXPECT_EQ(a.tau_Nm, Vec2(10, 1));
  EXPECT_EQ(JointIoRearmReason(0.0125, 5), "re-armed at t=0.0125 s (cycle 5)");
}

TEST(JointIoCycle, RefusesBadCommandsAndCountsThem) {
  JointIoCycle cycle(Config(), 0);
  const Vec2 applied = Cycle(cycle, 0, Command(0, Vec2(10, 1))).tau_Nm;
  const JointIoAnswer nan = Cycle(cycle, 1, Command(1, Vec2(NAN, 1)));
  EXPECT_EQ(nan.event, SafetyEvent::kNonFinite);
  EXPECT_EQ(nan.samples_rejected, 1u);
  EXPECT_EQ(nan.deadline_missed, 0u);
  EXPECT_EQ(nan.tau_Nm, applied);
  const JointIoAnswer big = Cycle(cycle, 2, Command(2, Vec2(10, 151)));
  EXPECT_EQ(big.event, SafetyEvent::kOutOfRange);
  EXPECT_EQ(big.tau_Nm, applied);
}

TEST(JointIoCycle, WallScreensStaleForeignAndRepeatedCommandsWhileWaiting) {
  JointIoCycle cycle(Config(), 0);
  cycle.Read(Sample(7), 7 * kH);
  const std::uint64_t stamp = 100 * kMs;
  const std::string rogue = "rogue";
  EXPECT_FALSE(cycle.Screen({6, 97 * kMs, Vec2(10, 1), &kController}, 7, stamp, 101 * kMs));
  EXPECT_FALSE(cycle.Screen({7, stamp, Vec2(10, 1), &rogue}, 7, stamp, 101 * kMs));
  EXPECT_TRUE(cycle.Screen({7, stamp, Vec2(NAN, 1), &kController}, 7, stamp, 101 * kMs));
  const CommandView good{7, stamp, Vec2(10, 1), &kController};
  ASSERT_TRUE(cycle.Screen(good, 7, stamp, 101 * kMs));
  JointIoAnswerInput in = Answer(7, good);
  in.stamp_ns = stamp;
  in.now_ns = 101 * kMs;
  const JointIoAnswer a = cycle.Answer(in);
  EXPECT_EQ(a.event, SafetyEvent::kNone);
  ASSERT_TRUE(a.latency_us.has_value());
  EXPECT_DOUBLE_EQ(*a.latency_us, 1000.0);  // stamp → use, on this process's clock
  // Next period: the same answer arriving again answers an older JointState.
  cycle.Read(Sample(8), 8 * kH);
  EXPECT_FALSE(cycle.Screen(good, 8, stamp + 2500000, 103 * kMs));
}

TEST(JointIoCycle, TheControllersLostLivelinessTripsTheSafeStopAtOnce) {
  const JointIoCycleConfig c = Config();
  JointIoCycle cycle(c, 2);  // two losses before the contract started: not faults
  CommandLiveliness l{2, 0};
  EXPECT_FALSE(cycle.StopWaiting(l));
  Cycle(cycle, 0, Command(0, Vec2(10, 1)));
  l = {3, 0};  // lost, and no writer alive
  EXPECT_TRUE(cycle.StopWaiting(l));
  const JointIoReadout r = cycle.Read(Sample(1), kH);
  JointIoAnswerInput in = Answer(1, std::nullopt);
  in.liveliness = l;
  const JointIoAnswer a = cycle.Answer(in);
  EXPECT_TRUE(a.stopped);
  EXPECT_EQ(a.stop_reason, SafetyEvent::kLivelinessLost);
  EXPECT_EQ(a.tau_Nm, Hold(c, r.joint.q_rad, r.joint.qd_rad_s));
  EXPECT_TRUE(cycle.StopWaiting({3, 0}));  // held for that reason: lockstep no longer waits
}

TEST(JointIoCycle, ALostWriterWhileAnotherLivesIsNoFault) {
  JointIoCycle cycle(Config(), 0);
  Cycle(cycle, 0, Command(0, Vec2(10, 1)));
  cycle.Read(Sample(1), kH);
  JointIoAnswerInput in = Answer(1, Command(1, Vec2(10, 1)));
  in.liveliness = {1, 1};  // a rogue writer fell silent; the controller lives
  EXPECT_FALSE(cycle.Answer(in).stopped);
  EXPECT_FALSE(cycle.StopWaiting({1, 0}));  // that loss is already accounted for
}

// After a host pause longer than the lease the middleware reports the controller's liveliness
// lost while its answer to this very JointState is in: that answer proves it alive.
TEST(JointIoCycle, ALossReportedWithAValidAnswerIsNoFault) {
  JointIoCycle cycle(Config(), 0);
  Cycle(cycle, 0, Command(0, Vec2(10, 1)));
  cycle.Read(Sample(1), kH);
  JointIoAnswerInput in = Answer(1, Command(1, Vec2(10, 1)));
  in.liveliness = {1, 0};
  EXPECT_FALSE(cycle.Answer(in).stopped);
  EXPECT_FALSE(cycle.StopWaiting({1, 0}));  // accounted for
  cycle.Read(Sample(2), 2 * kH);
  JointIoAnswerInput silent = Answer(2, std::nullopt);
  silent.liveliness = {2, 0};  // lost again, and this time no answer: gone
  const JointIoAnswer a = cycle.Answer(silent);
  EXPECT_TRUE(a.stopped);
  EXPECT_EQ(a.stop_reason, SafetyEvent::kLivelinessLost);
}

// Right after joint_io's own ticks were skipped (a host pause), a loss without an answer is not
// taken as the controller's end either: the miss rule judges the next cycles.
TEST(JointIoCycle, ALossRightAfterOwnPauseIsLeftToTheMissRule) {
  JointIoCycle cycle(Config(), 0);
  Cycle(cycle, 0, Command(0, Vec2(10, 1)));
  cycle.Read(Sample(1), kH);
  JointIoAnswerInput in = Answer(1, std::nullopt);
  in.liveliness = {1, 0};
  in.paused_within_lease = true;
  const JointIoAnswer a = cycle.Answer(in);
  EXPECT_FALSE(a.stopped);
  EXPECT_EQ(a.event, SafetyEvent::kMissed);  // counted as a miss, the torque held
  EXPECT_FALSE(cycle.StopWaiting({1, 0}));
}

TEST(JointIoCycle, ARepeatedDeviceSampleGetsNoNewTorque) {
  JointIoCycleConfig c = Config();
  c.joint_io.safety.max_torque_rate_Nm_s = Vec2(4000, 400);
  JointIoCycle cycle(c, 0);
  Cycle(cycle, 0, Command(0, Vec2(0, 0)));
  const Vec2 first = Cycle(cycle, 1, Command(1, Vec2(100, 10))).tau_Nm;
  cycle.Read(Sample(1), 2 * kH);  // the plant was late: the same device sample again
  JointIoAnswerInput in = Answer(2, Command(2, Vec2(100, 10)));
  in.device_seq = 1;
  const JointIoAnswer a = cycle.Answer(in);
  EXPECT_EQ(a.tau_Nm, first);  // repeated, not ramped further
  EXPECT_FALSE(a.rate_limited);
}

// The device stream lost (the plant or encoder card gone): the same sample read again for
// device_lost_periods cycles means nothing new for that many periods: the safe hold at once, on
// the last valid state, and no JointState. Fewer repeats are a late device, still published.
TEST(JointIoCycle, ALostDeviceStreamHoldsWithinDeviceLostPeriods) {
  const JointIoCycleConfig c = Config();
  JointIoCycle cycle(c, 0);
  for (std::uint64_t k = 0; k < 3; ++k) Cycle(cycle, k, Command(k, Vec2(5, 1)));
  const int limit = c.joint_io.safety.device_lost_periods;
  EXPECT_GT(limit, c.joint_io.safety.missed_limit);
  for (int repeat = 1; repeat < limit; ++repeat) {  // late samples: still published
    const JointIoReadout r = cycle.Read(Sample(2), static_cast<double>(2 + repeat) * kH);
    EXPECT_TRUE(r.valid) << repeat;
    EXPECT_FALSE(r.device_lost || r.stopped) << repeat;
  }
  const JointIoReadout lost = cycle.Read(Sample(2), static_cast<double>(2 + limit) * kH);
  EXPECT_FALSE(lost.valid);
  EXPECT_TRUE(lost.device_lost && lost.stopped && lost.safe_stopped);
  EXPECT_TRUE(cycle.safe_stopped());
  EXPECT_EQ(lost.tau_applied_Nm, Hold(c, Sample(2).reading.q_rad, Vec2::Zero()));
  const JointIoReadout again = cycle.Read(Sample(2), static_cast<double>(3 + limit) * kH);
  EXPECT_FALSE(again.valid || again.stopped);  // reported once
  // The stream back (a new sample): JointStates again, still held until a re-arm.
  const JointIoReadout back = cycle.Read(Sample(3), static_cast<double>(4 + limit) * kH);
  EXPECT_TRUE(back.valid && back.safe_stopped);
}

// Lockstep: the device silent beyond its wall-clock bound (main.cc times it) holds at once on
// the last state, once; the hold stays when the stream comes back. Before the contract has
// started (no valid command yet) silence is no fault.
TEST(JointIoCycle, ASilentDeviceInLockstepHoldsAtOnce) {
  const JointIoCycleConfig c = Config();
  JointIoCycle early(c, 0);
  early.Read(Sample(0), 0);
  EXPECT_FALSE(early.DeviceSilent());
  EXPECT_FALSE(early.safe_stopped());

  JointIoCycle cycle(c, 0);
  for (std::uint64_t k = 0; k < 3; ++k) Cycle(cycle, k, Command(k, Vec2(5, 1)));
  EXPECT_TRUE(cycle.DeviceSilent());
  EXPECT_TRUE(cycle.safe_stopped());
  EXPECT_FALSE(cycle.DeviceSilent());  // entered once
  const JointIoReadout back = cycle.Read(Sample(3), 3 * kH);
  EXPECT_TRUE(back.valid && back.safe_stopped);
  EXPECT_EQ(back.tau_applied_Nm, Hold(c, Sample(2).reading.q_rad, Vec2::Zero()));
  const JointIoAnswer held = cycle.Answer(Answer(3, Command(3, Vec2(5, 1))));
  EXPECT_NE(held.tau_Nm, Vec2(5, 1));  // valid commands do not resume it: re-arm only
}

// Before the controller's first answer (start-up) a slow device is not a lost stream.
TEST(JointIoCycle, ARepeatedSampleBeforeTheFirstAnswerIsNoFault) {
  JointIoCycle cycle(Config(), 0);
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(cycle.Read(Sample(0), i * kH).valid);
  EXPECT_FALSE(cycle.safe_stopped());
}

// A fault bit in a device sample (e-stop, amplifier): the safe hold at once, on that sample's
// state (the encoders are fine), still published; it lasts until a re-arm.
TEST(JointIoCycle, ADeviceFaultHoldsAtOnce) {
  const JointIoCycleConfig c = Config();
  JointIoCycle cycle(c, 0);
  for (std::uint64_t k = 0; k < 3; ++k) Cycle(cycle, k, Command(k, Vec2(5, 1)));
  DeviceSample faulted = Sample(3);
  faulted.faults = IMP_JOINT_FAULT_AMPLIFIER;
  const JointIoReadout r = cycle.Read(faulted, 3 * kH);
  EXPECT_TRUE(r.stopped && r.safe_stopped && r.valid);
  EXPECT_EQ(r.stop_reason, SafetyEvent::kDeviceFault);
  EXPECT_EQ(r.faults, IMP_JOINT_FAULT_AMPLIFIER);
  const JointIoAnswer a = cycle.Answer(Answer(3, Command(3, Vec2(5, 1))));
  EXPECT_EQ(a.tau_Nm, Hold(c, faulted.reading.q_rad, r.joint.qd_rad_s));  // not the command
  faulted.seq = 4;
  EXPECT_FALSE(cycle.Read(faulted, 4 * kH).stopped);  // already held: reported once
  EXPECT_FALSE(cycle.Answer(Answer(4, Command(4, Vec2(5, 1)))).rearmed);
  EXPECT_TRUE(cycle.safe_stopped());
}

// Three answered cycles, then device sample 3 with `faults` read (the hold) and answered with a
// re-arm request: the device is to be reset. Returns that sample.
DeviceSample HeldAndReArmed(JointIoCycle& cycle, std::uint32_t faults) {
  for (std::uint64_t k = 0; k < 3; ++k) Cycle(cycle, k, Command(k, Vec2(5, 1)));
  DeviceSample faulted = Sample(3);
  faulted.faults = faults;
  EXPECT_TRUE(cycle.Read(faulted, 3 * kH).stopped);
  JointIoAnswerInput rearm = Answer(3, Command(3, Vec2(5, 1)));
  rearm.rearm_requested = true;
  const JointIoAnswer reset = cycle.Answer(rearm);
  EXPECT_TRUE(reset.reset_device);
  EXPECT_FALSE(reset.rearmed || reset.rearm_refused);
  EXPECT_NE(reset.tau_Nm, Vec2(5, 1));
  return faulted;
}

// A re-arm after a device fault asks the device to reset its faults first, and re-arms at the
// first sample that reports none (the cause was gone: the reset cleared the latch); until then
// the arm stays held, never given the controller's torque.
TEST(JointIoCycle, AReArmAfterADeviceFaultResetsTheDeviceThenReArms) {
  JointIoCycle cycle(Config(), 0);
  DeviceSample faulted = HeldAndReArmed(cycle, IMP_JOINT_FAULT_AMPLIFIER);
  faulted.seq = 4;  // sent before the box saw the reset
  cycle.Read(faulted, 4 * kH);
  const JointIoAnswer still = cycle.Answer(Answer(4, Command(4, Vec2(5, 1))));
  EXPECT_FALSE(still.rearmed || still.rearm_refused);
  EXPECT_NE(still.tau_Nm, Vec2(5, 1));
  const JointIoAnswer rearmed = Cycle(cycle, 5, Command(5, Vec2(5, 1)));  // healthy
  EXPECT_TRUE(rearmed.rearmed);
  EXPECT_FALSE(rearmed.reset_device || rearmed.rearm_refused);
  EXPECT_EQ(rearmed.tau_Nm, Vec2(5, 1));
  EXPECT_FALSE(cycle.safe_stopped());
}

// The device still reports the fault after the reset (an e-stop chain still open): after
// device_lost_periods samples the re-arm is refused and the arm stays held.
TEST(JointIoCycle, AReArmIsRefusedWhileTheDeviceStillReportsTheFault) {
  const JointIoCycleConfig c = Config();
  JointIoCycle cycle(c, 0);
  DeviceSample faulted = HeldAndReArmed(cycle, IMP_JOINT_FAULT_ESTOP);
  const int wait = c.joint_io.safety.device_lost_periods;
  for (int i = 1; i <= wait; ++i) {
    faulted.seq = 3 + i;
    cycle.Read(faulted, faulted.seq * kH);
    const JointIoAnswer a = cycle.Answer(Answer(faulted.seq, Command(faulted.seq, Vec2(5, 1))));
    EXPECT_FALSE(a.rearmed) << i;
    EXPECT_NE(a.tau_Nm, Vec2(5, 1)) << i;
    EXPECT_EQ(a.rearm_refused, i == wait) << i;
    if (a.rearm_refused) {
      EXPECT_EQ(a.refused_faults, IMP_JOINT_FAULT_ESTOP);
    }
  }
  EXPECT_TRUE(cycle.safe_stopped());
  EXPECT_EQ(JointIoRearmRefusedReason(0.03, 12, IMP_JOINT_FAULT_ESTOP),
            "re-arm refused at t=0.0300 s (cycle 12): the device still reports: e-stop");
}

// An encoder error: held at once, and the positions of that sample are not used.
TEST(JointIoCycle, AnEncoderErrorHoldsOnTheLastGoodState) {
  const JointIoCycleConfig c = Config();
  JointIoCycle cycle(c, 0);
  for (std::uint64_t k = 0; k < 3; ++k) Cycle(cycle, k, Command(k, Vec2(5, 1)));
  DeviceSample broken = Sample(3);
  broken.reading.q_rad = Vec2(3.0, 3.0);  // what a broken encoder might read
  broken.faults = IMP_JOINT_FAULT_ENCODER;
  const JointIoReadout r = cycle.Read(broken, 3 * kH);
  EXPECT_TRUE(r.stopped && r.safe_stopped);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.tau_applied_Nm, Hold(c, Sample(2).reading.q_rad, Vec2::Zero()));
  // Such a sample gets no JointState and no answer: the process steps the re-arm alone, which
  // resets the device; the first healthy sample's answer re-arms.
  EXPECT_TRUE(cycle.device_faulted());
  EXPECT_TRUE(cycle.StepRearm(true).reset_device);
  broken.seq = 4;
  cycle.Read(broken, 4 * kH);
  EXPECT_FALSE(cycle.StepRearm(false).rearmed);
  EXPECT_TRUE(Cycle(cycle, 5, Command(5, Vec2(5, 1))).rearmed);
  EXPECT_FALSE(cycle.device_faulted() || cycle.safe_stopped());
}

}  // namespace
}  // namespace imp
