// The UDP process image of docs/hardware.md: the codec against byte vectors written from the
// frame tables there (CRC from Python's zlib.crc32), every decode error, the order of frames
// (SequenceWindow) and the emulated box (ImageBox): its answers, faults, latching and watchdog.

#include "joint_io/udp_image/process_image.h"

#include <gtest/gtest.h>

#include <vector>

#include "joint_io/udp_image/sequence_window.h"
#include "udp_image_emulator/image_box.h"

namespace imp {
namespace {

using Bytes = std::vector<std::uint8_t>;

// docs/hardware.md, input frame: seq 0x01020304, echo 0x0A0B0C0D, time 0x1122334455667788 ns,
// positions −1 and 65536 counts, velocities 0 and −2 counts/s, status 0x0083.
const Bytes kInput = {0x50, 0x49, 0x01, 0x01, 0x04, 0x03, 0x02, 0x01, 0x0D, 0x0C, 0x0B,
                      0x0A, 0x88, 0x77, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11, 0xFF, 0xFF,
                      0xFF, 0xFF, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0xFE,
                      0xFF, 0xFF, 0xFF, 0x83, 0x00, 0x00, 0x00, 0xE6, 0x5A, 0x90, 0x1B};
// Output frame: seq 5, echo 0x01020304, torques 1.5 and −0.25 N·m (µN·m), control 0x0001.
const Bytes kOutput = {0x50, 0x49, 0x01, 0x02, 0x05, 0x00, 0x00, 0x00, 0x04, 0x03,
                       0x02, 0x01, 0x60, 0xE3, 0x16, 0x00, 0x70, 0x2F, 0xFC, 0xFF,
                       0x01, 0x00, 0x00, 0x00, 0x71, 0x88, 0xBC, 0x7C};

TEST(ProcessImage, Crc32IsTheIeeeOne) {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(pi::Crc32(check, sizeof(check)), 0xCBF43926u);
}

TEST(ProcessImage, InputFrameMatchesTheManual) {
  pi::InputFrame f;
  f.seq = 0x01020304;
  f.echo = 0x0A0B0C0D;
  f.time_ns = 0x1122334455667788ull;
  f.position_counts = {-1, 65536};
  f.velocity_counts_s = {0, -2};
  f.status = pi::kOperational | pi::kEnabled | pi::kVelocityValid;
  const auto bytes = pi::Encode(f);
  EXPECT_EQ(Bytes(bytes.begin(), bytes.end()), kInput);
  const auto back = pi::DecodeInput(kInput.data(), kInput.size());
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->seq, f.seq);
  EXPECT_EQ(back->echo, f.echo);
  EXPECT_EQ(back->time_ns, f.time_ns);
  EXPECT_EQ(back->position_counts, f.position_counts);
  EXPECT_EQ(back->velocity_counts_s, f.velocity_counts_s);
  EXPECT_EQ(back->status, f.status);
}

TEST(ProcessImage, OutputFrameMatchesTheManual) {
  pi::OutputFrame f;
  f.seq = 5;
  f.echo = 0x01020304;
  f.torque_uNm = {pi::TorqueToSetpoint(1.5), pi::TorqueToSetpoint(-0.25)};
  f.control = pi::kEnable;
  const auto bytes = pi::Encode(f);
  EXPECT_EQ(Bytes(bytes.begin(), bytes.end()), kOutput);
  const auto back = pi::DecodeOutput(kOutput.data(), kOutput.size());
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->torque_uNm[0], 1500000);
  EXPECT_EQ(back->torque_uNm[1], -250000);
  EXPECT_EQ(back->control, pi::kEnable);
}

pi::DecodeError InputError(Bytes b) {
  pi::DecodeError e = pi::DecodeError::kNone;
  EXPECT_FALSE(pi::DecodeInput(b.data(), b.size(), &e).has_value());
  return e;
}

TEST(ProcessImage, EveryMalformedFrameIsRefusedWithItsReason) {
  EXPECT_EQ(InputError(Bytes(kInput.begin(), kInput.end() - 1)), pi::DecodeError::kSize);
  Bytes b = kInput;
  b[0] = 0x51;
  EXPECT_EQ(InputError(b), pi::DecodeError::kMagic);
  b = kInput;
  b[2] = 2;
  EXPECT_EQ(InputError(b), pi::DecodeError::kVersion);
  EXPECT_EQ(InputError(Bytes(kOutput)), pi::DecodeError::kSize);
  b = kInput;
  b[20] ^= 0x01;  // one bit of a position
  EXPECT_EQ(InputError(b), pi::DecodeError::kCrc);
  // Reserved bytes set, with a CRC that matches them: refused all the same.
  b = kInput;
  b[38] = 1;
  const std::uint32_t crc = pi::Crc32(b.data(), 40);
  for (int i = 0; i < 4; ++i) b[40 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  EXPECT_EQ(InputError(b), pi::DecodeError::kReserved);
  // An input frame is not an output frame (same size would still differ in type).
  pi::DecodeError e = pi::DecodeError::kNone;
  EXPECT_FALSE(pi::DecodeOutput(kInput.data(), kInput.size(), &e).has_value());
  EXPECT_EQ(e, pi::DecodeError::kSize);
}

TEST(ProcessImage, SetpointsRoundAndClamp) {
  EXPECT_EQ(pi::TorqueToSetpoint(0.0000004), 0);
  EXPECT_EQ(pi::TorqueToSetpoint(-0.0000006), -1);
  EXPECT_EQ(pi::TorqueToSetpoint(1e6), INT32_MAX);
  EXPECT_EQ(pi::TorqueToSetpoint(-1e6), INT32_MIN);
}

TEST(SequenceWindow, GapsAreLostOldFramesLateWrapAroundIsOneStep) {
  pi::SequenceWindow w;
  EXPECT_EQ(w.Accept(0xFFFFFFFEu), 1u);
  EXPECT_EQ(w.Accept(0xFFFFFFFFu), 2u);
  EXPECT_EQ(w.Accept(0u), 3u);  // wraps
  EXPECT_EQ(w.Accept(3u), 6u);  // 1 and 2 lost
  EXPECT_EQ(w.lost(), 2u);
  EXPECT_FALSE(w.Accept(3u).has_value());  // duplicate
  EXPECT_FALSE(w.Accept(1u).has_value());  // late
  EXPECT_EQ(w.late(), 2u);
  EXPECT_EQ(w.Accept(4u), 7u);
}

TEST(SequenceWindow, AJumpFarBackIsTheBoxRestarting) {
  pi::SequenceWindow w;
  w.Accept(50000);
  EXPECT_EQ(w.Accept(1), 2u);
  EXPECT_EQ(w.restarts(), 1u);
  EXPECT_EQ(w.Accept(2), 3u);
}

// A box with the faults `f`; one output frame enabling it and answering the frame `echo`.
Bytes Output(std::uint32_t seq, std::uint32_t echo, double tau1_Nm, std::uint16_t control) {
  pi::OutputFrame o;
  o.seq = seq;
  o.echo = echo;
  o.torque_uNm = {pi::TorqueToSetpoint(tau1_Nm), 0};
  o.control = control;
  const auto b = pi::Encode(o);
  return Bytes(b.begin(), b.end());
}

JointReading At(double q1) {
  JointReading r;
  r.q_rad = Vec2(q1, -0.5);
  return r;
}

TEST(ImageBox, EachSampleIsOneFrameAndItsAnswerTheTorqueOfThatSample) {
  tools::ImageBoxConfig config;
  config.counts_per_rad = 1000;
  tools::ImageBox box(config);
  const Bytes hello = Output(1, 0, 0, 0);
  EXPECT_FALSE(box.OnOutput(hello.data(), hello.size(), 0).has_value());
  const Bytes enable = Output(2, 0, 0, pi::kEnable | pi::kFaultReset);
  box.OnOutput(enable.data(), enable.size(), 0);
  EXPECT_TRUE(box.enabled());
  const auto frame = box.OnSample(0.0025, 77, At(0.1234));
  ASSERT_TRUE(frame.has_value());
  const auto in = pi::DecodeInput(frame->data(), frame->size());
  ASSERT_TRUE(in.has_value());
  EXPECT_EQ(in->seq, 1u);
  EXPECT_EQ(in->echo, 2u);
  EXPECT_EQ(in->position_counts[0], 123);  // 0.1234 rad × 1000 counts/rad, rounded
  EXPECT_EQ(in->position_counts[1], -500);
  EXPECT_EQ(in->status, pi::kOperational | pi::kEnabled);
  EXPECT_EQ(in->time_ns, 2500000u);
  const Bytes answer = Output(3, 1, 12.5, pi::kEnable);
  const auto torque = box.OnOutput(answer.data(), answer.size(), 0.003);
  ASSERT_TRUE(torque.has_value());
  EXPECT_EQ(torque->plant_seq, 77u);
  EXPECT_DOUBLE_EQ(torque->tau_Nm[0], 12.5);
  // An answer to an older frame than the last one sent: the host is behind, ignored.
  box.OnSample(0.005, 78, At(0.1));
  const Bytes late = Output(4, 1, 1.0, pi::kEnable);
  EXPECT_FALSE(box.OnOutput(late.data(), late.size(), 0.0055).has_value());
  EXPECT_EQ(box.counters().stale_outputs, 1u);
}

TEST(ImageBox, ADroppedFrameIsAnsweredThroughTheLastOneSent) {
  tools::ImageBoxConfig config;
  config.faults.stall = {0.004, 0.001};  // frame 2 (t = 0.0045) never leaves the box
  tools::ImageBox box(config);
  const Bytes enable = Output(1, 0, 0, pi::kEnable);
  box.OnOutput(enable.data(), enable.size(), 0);
  ASSERT_TRUE(box.OnSample(0.0025, 10, At(0)).has_value());
  EXPECT_FALSE(box.OnSample(0.0045, 11, At(0)).has_value());
  // The host saw frame 1 only and answers it again: the plant's sample 11 gets that torque.
  const Bytes again = Output(2, 1, 2.0, pi::kEnable);
  const auto torque = box.OnOutput(again.data(), again.size(), 0.005);
  ASSERT_TRUE(torque.has_value());
  EXPECT_EQ(torque->plant_seq, 11u);
  const auto next = box.OnSample(0.0075, 12, At(0));
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(pi::DecodeInput(next->data(), next->size())->seq, 3u);  // the host sees the gap
}

TEST(ImageBox, FaultsAreLatchedUntilAResetWithTheCauseGone) {
  tools::ImageBoxConfig config;
  config.faults.amp_fault = {1.0, 0.1};
  tools::ImageBox box(config);
  const Bytes enable = Output(1, 0, 0, pi::kEnable);
  box.OnOutput(enable.data(), enable.size(), 0);
  EXPECT_EQ(box.status(0.5) & pi::kAmpFault, 0);
  box.OnSample(1.05, 1, At(0));
  EXPECT_NE(box.status(1.05) & pi::kAmpFault, 0);
  EXPECT_NE(box.status(1.5) & pi::kAmpFault, 0);  // latched after the cause is gone
  const Bytes reset = Output(2, 0, 0, pi::kEnable | pi::kFaultReset);
  box.OnOutput(reset.data(), reset.size(), 1.5);
  EXPECT_EQ(box.status(1.5) & pi::kAmpFault, 0);
}

TEST(ImageBox, TheWatchdogTurnsTheAmplifiersOffWithoutOutputFrames) {
  tools::ImageBoxConfig config;
  config.watchdog_s = 0.02;
  tools::ImageBox box(config);
  const Bytes enable = Output(1, 0, 0, pi::kEnable);
  box.OnOutput(enable.data(), enable.size(), 0);
  box.OnSample(0.001, 1, At(0));
  box.Tick(0.015);
  EXPECT_TRUE(box.enabled());
  box.Tick(0.025);
  EXPECT_FALSE(box.enabled());
  EXPECT_NE(box.status(0.025) & pi::kWatchdog, 0);
  // Amplifiers off: no torque reaches the plant (the brakes hold), even if asked for one; the
  // answer is counted.
  const Bytes answer = Output(2, 1, 5.0, pi::kEnable);
  EXPECT_FALSE(box.OnOutput(answer.data(), answer.size(), 0.026).has_value());
  EXPECT_EQ(box.counters().disabled_outputs, 1u);
}

}  // namespace
}  // namespace imp
