// imp_record's pieces without DDS: topic patterns, lost-sample counting, the reader QoS it
// derives from the writers' class.

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "imp/error.h"
#include "imp/mcap/writer.h"
#include "imp/transport/cdr.h"
#include "record/loss_counter.h"
#include "record/recorder.h"
#include "record/recording_gaps.h"
#include "record/topic_filter.h"

namespace imp::record {
namespace {

TEST(TopicFilterTest, WildcardsMatchAnyRunIncludingSlashes) {
  EXPECT_TRUE(WildcardMatch("imp/*", "imp/joint_state"));
  EXPECT_TRUE(WildcardMatch("*", "sim/plant_truth"));
  EXPECT_TRUE(WildcardMatch("*state", "imp/controller_state"));
  EXPECT_TRUE(WildcardMatch("*/plant_*", "sim/plant_wrench"));
  EXPECT_TRUE(WildcardMatch("imp/joint_state", "imp/joint_state"));
  EXPECT_FALSE(WildcardMatch("imp/joint_state", "imp/joint_states"));
  EXPECT_FALSE(WildcardMatch("sim/*", "imp/wrench"));
  EXPECT_FALSE(WildcardMatch("", "imp/wrench"));
  EXPECT_TRUE(WildcardMatch("**a*b", "xxaxxb"));
}

TEST(TopicFilterTest, AllowAndBlockSelectTopics) {
  EXPECT_EQ(SelectTopics({}, {}).size(), contract::AllTopics().size());
  const auto sim = SelectTopics({"sim/*"}, {});
  ASSERT_EQ(sim.size(), 4u);
  for (const auto& t : sim) EXPECT_EQ(std::string(t.name).rfind("sim/", 0), 0u);
  const auto no_diag = SelectTopics({}, {"imp/diagnostics", "sim/*"});
  EXPECT_EQ(no_diag.size(), contract::AllTopics().size() - 5);
  EXPECT_THROW(SelectTopics({"nope/*"}, {}), Error);    // matches nothing: a typo
  EXPECT_THROW(SelectTopics({"sim/*"}, {"*"}), Error);  // nothing left
  EXPECT_THROW(SplitPatterns("a,,b", "--allow"), Error);
  EXPECT_EQ(SplitPatterns("a,b", "--allow").size(), 2u);
}

TEST(LossCounterTest, GapsPerSourceAndRepeats) {
  LossCounter c;
  c.Add("joint_io", 10);
  c.Add("joint_io", 11);
  c.Add("joint_io", 14);  // 12, 13 lost
  c.Add("plant", 0);
  c.Add("plant", 2);      // 1 lost
  c.Add("joint_io", 14);  // repeat
  c.Add("joint_io", 3);   // restart
  EXPECT_EQ(c.lost(), 3u);
  EXPECT_EQ(c.lost_by_source().at("joint_io"), 2u);
  EXPECT_EQ(c.lost_by_source().at("plant"), 1u);
  EXPECT_EQ(c.out_of_order(), 2u);
}

TEST(RecorderQosTest, MatchesTheWritersClassWithoutDeadlineOrLease) {
  contract::TopicQos writer;
  writer.reliable = true;
  writer.history_depth = 0;
  writer.transient_local = true;
  writer.deadline = std::chrono::milliseconds(5);
  writer.liveliness_lease = std::chrono::milliseconds(25);
  const contract::TopicQos r = RecorderQos(writer, false);
  EXPECT_TRUE(r.reliable);
  EXPECT_TRUE(r.transient_local);
  EXPECT_GT(r.history_depth, 0);  // keep-last: never refuses a sample
  EXPECT_FALSE(r.deadline.has_value());
  EXPECT_FALSE(r.liveliness_lease.has_value());
  EXPECT_FALSE(RecorderQos(writer, true).reliable);
  EXPECT_EQ(DescribeQos(writer), "reliable,keep_all,transient_local,deadline=0.005s,lease=0.025s");
}

// A recording with known holes: joint_io's JointState 0..9 without 4 and 7 (7 is not seen: no
// later sample of that writer comes before the cut-off), a second JointState writer with its own
// count, a re-sent sample, and an echo stream (JointCommand) with a hole, which is not judged by
// its sequence numbers but against what another reader received.
TEST(RecordingGapsTest, CountsMissingSamplesOfCountedStreamsBeforeTheCutOff) {
  const std::string path = "/tmp/imp_recording_gaps_" + std::to_string(getpid()) + ".mcap";
  {
    mcap::Writer w(path, {});
    const auto channel = [&](const char* topic) { return w.AddChannel(0, topic, "cdr", {}); };
    const std::uint16_t js = channel("imp/joint_state"), cmd = channel("imp/joint_command"),
                        wrench = channel("imp/wrench");
    const auto put = [&](std::uint16_t ch, const auto& v, std::uint64_t log_ns) {
      const auto bytes = transport::SerializeCdr(v);
      w.Write(ch, static_cast<std::uint32_t>(v.header.seq), log_ns, 0, bytes.data(), bytes.size());
    };
    for (std::uint64_t k = 0; k < 10; ++k) {
      const std::uint64_t t = 1000 + 10 * k;  // log time; the cut-off is 1075 (before k = 8)
      msg::JointState s;
      if (k != 4 && k != 7) {
        s.header = {0, k, "joint_io"};
        put(js, s, t);
      }
      if (k % 3 == 0) {
        s.header = {0, 100 + k / 3, "joint_io_2"};  // a second writer: its own count
        put(js, s, t);
      }
      msg::Wrench f;
      f.header = {0, k, "force_sensor"};
      put(wrench, f, t);
      put(wrench, f, t + 1);  // re-sent: counts once
      if (k != 5) {
        msg::JointCommand c;
        c.header = {0, k, "impedance_controller"};
        put(cmd, c, t);
      }
    }
    w.Close();
  }
  std::map<std::string, StreamGaps> by;
  for (const StreamGaps& g : RecordingGapsBefore(path, 1075)) by[g.topic + "@" + g.source] = g;
  ASSERT_EQ(by.size(), 3u);  // JointCommand echoes JointStates: not judged by its numbers
  EXPECT_EQ(by["imp/joint_state@joint_io"].missing, 1u);  // 4
  EXPECT_EQ(by["imp/joint_state@joint_io"].last_seq, 6u);
  EXPECT_EQ(by["imp/joint_state@joint_io_2"].missing, 0u);
  EXPECT_EQ(by["imp/joint_state@joint_io_2"].messages, 3u);  // 100, 101, 102
  EXPECT_EQ(by["imp/wrench@force_sensor"].missing, 0u);
  EXPECT_EQ(by["imp/wrench@force_sensor"].messages, 8u);
  // What another reader received from the echo stream: 5 was never in the file, 42 neither.
  EXPECT_EQ(MissingFromRecording(path, "imp/joint_command", "impedance_controller", {1, 2, 3}), 0u);
  EXPECT_EQ(MissingFromRecording(path, "imp/joint_command", "impedance_controller", {4, 5, 42}),
            2u);
  EXPECT_EQ(MissingFromRecording(path, "imp/joint_command", "somebody_else", {1}), 1u);
  EXPECT_THROW(RecordingGapsBefore(path + ".absent", 1075), Error);
  std::remove(path.c_str());
}

// Schema version 2: the log time is the sample's stamp, the receive time is the publish time,
// and the cut-off before a fault is on the receive time.
TEST(RecordingGapsTest, SchemaVersion2CutsOnThePublishTime) {
  const std::string path =
      ::testing::TempDir() + "/gaps_v2_" + std::to_string(::getpid()) + ".mcap";
  {
    mcap::Writer w(path, {});
    const std::uint16_t js = w.AddChannel(0, "imp/joint_state", "cdr", {});
    w.AddMetadata("recording", {{"schema_version", "2"}});
    for (std::uint64_t k = 0; k < 4; ++k) {
      msg::JointState s;
      s.header = {k * 2'500'000, k, "joint_io"};
      const auto bytes = transport::SerializeCdr(s);
      w.Write(js, static_cast<std::uint32_t>(k), s.header.stamp_ns, 1000 + 10 * k, bytes.data(),
              bytes.size());
    }
    w.Close();
  }
  const std::vector<StreamGaps> gaps = RecordingGapsBefore(path, 1025);  // receive times 1000..1020
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_EQ(gaps[0].messages, 3u);
  EXPECT_EQ(gaps[0].last_seq, 2u);
  std::remove(path.c_str());
}

TEST(RunClockTest, LockstepLogsSimulatedTimeAndUnstampedSamplesAtTheNewest) {
  RunClock clock(/*lockstep=*/true);
  using T = msg::MessageType;
  EXPECT_EQ(clock.LogTime(T::kModeCommand, 0), 0u);  // before any stamp
  EXPECT_EQ(clock.LogTime(T::kJointState, 2'500'000), 2'500'000u);
  EXPECT_EQ(clock.LogTime(T::kWrench, 5'000'000), 5'000'000u);
  EXPECT_EQ(clock.LogTime(T::kJointCommand, 2'500'000), 2'500'000u);  // late: its own stamp
  // Diagnostics are stamped on the wall clock even in lockstep: the newest simulated time.
  EXPECT_EQ(clock.LogTime(T::kDiagnostics, 987'654'321'000), 5'000'000u);
  EXPECT_EQ(clock.LogTime(T::kActuatorCommand, 0), 5'000'000u);
}

TEST(RunClockTest, WallClockLogsEveryStampAsIs) {
  RunClock clock(/*lockstep=*/false);
  using T = msg::MessageType;
  EXPECT_EQ(clock.LogTime(T::kDiagnostics, 7'000'000'000), 7'000'000'000u);
  EXPECT_EQ(clock.LogTime(T::kModeCommand, 0), 7'000'000'000u);  // imp_run's carries no stamp
  EXPECT_EQ(clock.LogTime(T::kJointState, 7'002'500'000), 7'002'500'000u);
}

}  // namespace
}  // namespace imp::record
