// Recordings of every schema version stay readable (docs/recording.md, "Schema versions"):
// tests/data/schema_v2_tanhd.mcap was recorded by the build before the IDL enums (commit
// 0e45897: imp_run --clock lockstep --law tanhd, 0.15 s, Fast DDS) and is read here through
// today's types, as imp_report and imp_replay read it.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "experiment/system_config.h"
#include "imp/contract/idl_text.h"
#include "imp/contract/topics.h"
#include "imp/mcap/reader.h"
#include "imp/transport/cdr.h"
#include "imp/transport/recorded_cdr.h"
#include "report/recorded_runs.h"
#include "score/state_score.h"

namespace imp {
namespace {

namespace tp = transport;

const std::string kFixture = std::string(IMP_SOURCE_DIR) + "/tests/data/schema_v2_tanhd.mcap";

/// Every payload of `topic` in the fixture, as recorded.
std::vector<std::vector<std::uint8_t>> Payloads(mcap::Reader& reader, const std::string& topic) {
  std::vector<std::vector<std::uint8_t>> out;
  reader.Rewind();
  mcap::Message m;
  while (reader.Next(&m)) {
    if (reader.channels().at(m.channel_id).topic == topic) out.push_back(m.data);
  }
  return out;
}

template <class T>
std::vector<T> Decoded(mcap::Reader& reader, const std::string& topic, int version) {
  std::vector<T> out;
  for (const auto& p : Payloads(reader, topic)) {
    out.push_back(tp::DeserializeRecordedCdr<T>(p.data(), p.size(), version));
  }
  return out;
}

TEST(SchemaVersions, Version2RecordingDecodesIntoTodaysEnums) {
  mcap::Reader reader(kFixture);
  ASSERT_EQ(mcap::RecordingSchemaVersion(reader.metadata()), 2);

  const auto states = Decoded<msg::ControllerState>(reader, contract::kControllerState, 2);
  ASSERT_EQ(states.size(), 60u);
  for (const msg::ControllerState& s : states) {
    EXPECT_EQ(s.law, msg::Law::kTanhd);
    EXPECT_EQ(s.law_name, "tanhd");
    EXPECT_EQ(s.mode, msg::Mode::kRunning);
    EXPECT_EQ(s.header.source, "impedance_controller");
  }
  EXPECT_GT(states.back().t_s, states.front().t_s);

  const auto commands = Decoded<msg::ModeCommand>(reader, contract::kModeCommand, 2);
  ASSERT_EQ(commands.size(), 2u);
  EXPECT_EQ(commands[0].command, msg::Command::kRun);
  EXPECT_EQ(commands[1].command, msg::Command::kStop);
  EXPECT_EQ(commands[0].target, "*");

  const auto diagnostics = Decoded<msg::Diagnostics>(reader, contract::kDiagnostics, 2);
  ASSERT_FALSE(diagnostics.empty());
  std::set<std::string> components;
  std::set<msg::Mode> modes;
  for (const msg::Diagnostics& d : diagnostics) {
    components.insert(d.component);
    modes.insert(d.mode);
    EXPECT_FALSE(d.reason.empty()) << d.component;
  }
  for (const char* c : contract::kComponents) EXPECT_EQ(components.count(c), 1u) << c;
  EXPECT_EQ(modes.count(msg::Mode::kRunning), 1u);

  // The types whose bytes did not change read the same through either path.
  for (const auto& p : Payloads(reader, contract::kJointState)) {
    const auto a = tp::DeserializeRecordedCdr<msg::JointState>(p.data(), p.size(), 2);
    EXPECT_EQ(a.mode, msg::Mode::kRunning);
    EXPECT_EQ(tp::SerializeCdr(a),
              tp::SerializeCdr(tp::DeserializeCdr<msg::JointState>(p.data(), p.size())));
  }
}

// The layouts really differ: a version 2 payload read as version 3 is refused, never misread.
TEST(SchemaVersions, Version2PayloadsAreNotTodaysLayout) {
  mcap::Reader reader(kFixture);
  for (const auto& p : Payloads(reader, contract::kControllerState)) {
    EXPECT_THROW(tp::DeserializeRecordedCdr<msg::ControllerState>(p.data(), p.size(), 3),
                 tp::TransportError);
  }
  for (const auto& p : Payloads(reader, contract::kModeCommand)) {
    EXPECT_THROW(tp::DeserializeRecordedCdr<msg::ModeCommand>(p.data(), p.size(), 3),
                 tp::TransportError);
  }
}

TEST(SchemaVersions, Version2ValueOutsideTodaysEnumIsRefused) {
  mcap::Reader reader(kFixture);
  std::vector<std::uint8_t> p = Payloads(reader, contract::kModeCommand).at(0);
  // ModeCommand v2: header (8 + 8 + 4 + "imp_run\0"), target (4 + "*\0"), command (1 byte).
  const std::size_t command_at = 4 + 8 + 8 + 4 + 8 + 4 + 2;
  ASSERT_EQ(p.at(command_at), 1);  // COMMAND_RUN
  p[command_at] = 9;
  try {
    tp::DeserializeRecordedCdr<msg::ModeCommand>(p.data(), p.size(), 2);
    FAIL() << "a command of 9 was accepted";
  } catch (const tp::TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("command = 9 is not a imp_msgs::Command"),
              std::string::npos)
        << e.what();
  }
  p.resize(command_at);  // cut before the command
  EXPECT_THROW(tp::DeserializeRecordedCdr<msg::ModeCommand>(p.data(), p.size(), 2),
               tp::TransportError);
}

TEST(SchemaVersions, TodaysVersionRoundTripsAndANewerOneIsRefused) {
  msg::ControllerState s;
  s.header = {42, 7, "impedance_controller"};
  s.law = msg::Law::kHogan;
  s.law_name = "hogan";
  s.mode = msg::Mode::kSafeStop;
  const auto bytes = tp::SerializeCdr(s);
  const auto back = tp::DeserializeRecordedCdr<msg::ControllerState>(bytes.data(), bytes.size(), 3);
  EXPECT_EQ(back.law, msg::Law::kHogan);
  EXPECT_EQ(back.law_name, "hogan");
  EXPECT_EQ(back.mode, msg::Mode::kSafeStop);
  try {
    tp::DeserializeRecordedCdr<msg::ControllerState>(bytes.data(), bytes.size(),
                                                     contract::kSchemaVersion + 1);
    FAIL() << "a newer schema version was read";
  } catch (const tp::TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("this build reads versions 1 to 3"), std::string::npos)
        << e.what();
  }
}

// imp_report scores the old file as the build that recorded it did: its imp_report printed
// |xi|L2 0.00013668044947975813 m, |xi'|L2 0.0025239056729134774 m/s for this file.
TEST(SchemaVersions, Version2RecordingScoresAsItsOwnBuildDid) {
  const std::vector<tools::RecordedRun> runs = tools::ReadRecordedRuns(kFixture);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].law, "tanhd");
  EXPECT_EQ(runs[0].provenance.at("schema_version"), "2");
  const SystemConfig config =
      LoadSystemConfig(std::string(IMP_SOURCE_DIR) + "/deploy/config/paper_experiment.yaml");
  const tools::ScoredRun scored = tools::ScoreControllerStates(config, runs[0].states, false);
  EXPECT_DOUBLE_EQ(scored.metrics.xi_L2_m, 0.00013668044947975813);
  EXPECT_DOUBLE_EQ(scored.metrics.xi_dot_L2_m_s, 0.0025239056729134774);
}

}  // namespace
}  // namespace imp
