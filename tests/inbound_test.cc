// The checks on incoming messages that have no step library of their own (wire/inbound.h), and
// force_sensor's handling of a corrupt reading. Regressions of what the fuzzers of tests/fuzz
// target: each bad sample is refused, a good one passes.

#include "wire/inbound.h"

#include <gtest/gtest.h>

#include <cmath>

#include "force_sensor/force_sensor.h"
#include "imp/contract/topics.h"
#include "imp/json/json.h"
#include "joint_io/joint_io.h"
#include "wire/convert.h"

namespace imp::wire {
namespace {

TEST(Inbound, PlantJointsMustBeFiniteAndPlausible) {
  msg::PlantJoints m;
  m.q_rad = {0.1, -0.1};
  EXPECT_TRUE(ValidPlantJoints(m));
  m.qd_rad_s = {NAN, 0};  // no velocity sensor: the field is not used
  EXPECT_TRUE(ValidPlantJoints(m));
  m.has_velocity = true;
  EXPECT_FALSE(ValidPlantJoints(m));
  m.qd_rad_s = {1, 2};
  EXPECT_TRUE(ValidPlantJoints(m));
  m.q_rad[1] = 1e300;  // its backward difference would overflow to Inf
  EXPECT_FALSE(ValidPlantJoints(m));
  m.q_rad[1] = INFINITY;
  EXPECT_FALSE(ValidPlantJoints(m));
}

TEST(Inbound, OneCorruptEncoderSampleWouldPoisonTheVelocityFilterForEver) {
  // Why joint_io refuses it at the device: the filter's state never recovers from a NaN.
  JointIoConfig c;
  c.velocity_cutoff_hz = 50;
  JointIo io(c);
  io.Read(0.0, {Vec2(0, 0), std::nullopt});
  msg::PlantJoints bad;
  bad.q_rad = {NAN, 0};
  ASSERT_FALSE(ValidPlantJoints(bad));
  io.Read(0.0025, FromMessage(bad));
  for (int k = 2; k < 10; ++k) io.Read(0.0025 * k, {Vec2(0, 0), std::nullopt});
  EXPECT_FALSE(io.Read(0.025, {Vec2(0, 0), std::nullopt}).qd_rad_s.allFinite());
}

TEST(Inbound, ActuatorCommandMustBeFinite) {
  msg::ActuatorCommand a;
  a.tau_Nm = {1e6, -1e6};  // the amplifiers saturate it
  EXPECT_TRUE(ValidActuatorCommand(a));
  a.tau_Nm[0] = NAN;
  EXPECT_FALSE(ValidActuatorCommand(a));
  a.tau_Nm = {0, -INFINITY};
  EXPECT_FALSE(ValidActuatorCommand(a));
}

TEST(Inbound, MalformedDiagnosticsAreRefused) {
  msg::Diagnostics d;
  d.component = "joint_io";
  d.mode = msg::Mode::kSafeStop;
  d.reason = "safe stop at t=3.0000 s (cycle 1200): commands missed their deadline";
  EXPECT_TRUE(ValidDiagnostics(d));
  auto bad = d;
  bad.component = "joint_io\",\"x";
  EXPECT_FALSE(ValidDiagnostics(bad));
  bad = d;
  bad.reason = std::string(msg::Diagnostics::kReasonMaxLength + 1, 'x');
  EXPECT_FALSE(ValidDiagnostics(bad));
  bad = d;
  bad.mode = static_cast<msg::Mode>(5);  // a Fast DDS reader delivers any 32-bit value
  EXPECT_FALSE(ValidDiagnostics(bad));
  bad = d;
  bad.latency_p99_us = NAN;
  EXPECT_FALSE(ValidDiagnostics(bad));
  bad = d;
  bad.component = "";
  EXPECT_FALSE(ValidDiagnostics(bad));
}

// A reason used to be refused (and the whole Diagnostics, mode and counters, dropped) when it held
// a quote, a backslash or a control character, because the JSON lines it was copied into were
// formatted by hand; they are written by nlohmann-json (DumpJson) now, so any reason is taken and
// survives the JSON line.
TEST(Inbound, DiagnosticsWithAnyReasonTextAreTakenAndSurviveJson) {
  msg::Diagnostics d;
  d.component = "joint_io";
  d.mode = msg::Mode::kSafeStop;
  for (const std::string& reason :
       {std::string("say \"stop\", then \\ and \\\" and a \"quoted\\\\path\""),
        std::string("line one\nline two\ttab\r\x01\x1f end"),
        std::string("\xce\xbe = 3 mm, \xcf\x84\xe2\x82\x81 > 150 N\xc2\xb7m \xe2\x9c\x93"),
        std::string(1, '\0') + "nul first"}) {
    d.reason = reason;
    EXPECT_TRUE(ValidDiagnostics(d)) << reason;
    const std::string line = DumpJson(Json{{"joint_io_reason", d.reason}, {"mode", d.mode}});
    EXPECT_EQ(line.find('\n'), std::string::npos) << line;  // still one line
    const Json back = Json::parse(line);
    EXPECT_EQ(back.at("joint_io_reason").get<std::string>(), reason) << line;
    EXPECT_EQ(back.at("mode").get<int>(), static_cast<int>(msg::Mode::kSafeStop));
  }
  // Bytes that are not UTF-8 (a corrupt or hostile writer) still give valid JSON.
  d.reason = "bad \xff\xfe byte";
  EXPECT_TRUE(ValidDiagnostics(d));
  const Json back = Json::parse(DumpJson(Json{{"reason", d.reason}}));
  EXPECT_EQ(back.at("reason").get<std::string>(), "bad \xef\xbf\xbd\xef\xbf\xbd byte");
}

TEST(Inbound, SafeStopTimeIsParsedWithoutExceptions) {
  EXPECT_DOUBLE_EQ(*SafeStopTime("safe stop at t=3.0025 s (cycle 1201): x"), 3.0025);
  EXPECT_FALSE(SafeStopTime("safe stop at t=abc"));  // std::stod threw here before
  EXPECT_FALSE(SafeStopTime("safe stop at t=nan s"));
  EXPECT_FALSE(SafeStopTime("re-armed"));
}

TEST(Inbound, ModeCommandRunsOrStopsOnlyItsTarget) {
  msg::ModeCommand c;
  c.target = "*";
  c.command = msg::Command::kRun;
  EXPECT_EQ(ClassifyModeCommand(c, "joint_io"), ModeRequest::kRun);
  c.target = "joint_io";
  c.command = msg::Command::kStop;
  EXPECT_EQ(ClassifyModeCommand(c, "joint_io"), ModeRequest::kStop);
  EXPECT_EQ(ClassifyModeCommand(c, "plant"), ModeRequest::kNone);
  c.command = static_cast<msg::Command>(7);
  EXPECT_EQ(ClassifyModeCommand(c, "joint_io"), ModeRequest::kNone);
}

TEST(Inbound, ForceSensorNeverPublishesACorruptReading) {
  ForceSensorConfig c;
  c.bias_samples = 2;
  ForceSensorProcessor p(c);
  Vec6 offset;
  offset << 1, -2, 3, 0.1, 0.2, 0.3;
  p.Update(offset);
  Vec6 huge = Vec6::Zero();
  huge(0) = 1e308;  // out of range: not a free-space reading, kept out of the bias
  EXPECT_FALSE(p.Update(huge).in_range);
  p.Update(offset);
  Vec6 contact = offset;
  contact(0) += 10.0;
  const WrenchSample good = p.Update(contact);
  EXPECT_TRUE(good.bias_ready);
  EXPECT_NEAR(good.planar_force_N()(0), 10.0, 1e-12);
  Vec6 nan = contact;
  nan(1) = NAN;
  const WrenchSample held = p.Update(nan);
  EXPECT_FALSE(held.in_range);
  EXPECT_TRUE(held.wrench.allFinite());
  EXPECT_EQ(held.wrench, good.wrench);                              // the last good wrench is held
  EXPECT_NEAR(p.Update(contact).planar_force_N()(0), 10.0, 1e-12);  // bias untouched
}

}  // namespace
}  // namespace imp::wire
