// imp_record's pieces without DDS: topic patterns, lost-sample counting, the reader QoS it
// derives from the writers' class.

#include <gtest/gtest.h>

#include "imp/error.h"
#include "record/loss_counter.h"
#include "record/recorder.h"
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
  EXPECT_EQ(SelectTopics({}, {}).size(), wire::AllTopics().size());
  const auto sim = SelectTopics({"sim/*"}, {});
  ASSERT_EQ(sim.size(), 4u);
  for (const auto& t : sim) EXPECT_EQ(std::string(t.name).rfind("sim/", 0), 0u);
  const auto no_diag = SelectTopics({}, {"imp/diagnostics", "sim/*"});
  EXPECT_EQ(no_diag.size(), wire::AllTopics().size() - 5);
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
  transport::TopicQos writer;
  writer.reliable = true;
  writer.history_depth = 0;
  writer.transient_local = true;
  writer.deadline = std::chrono::milliseconds(5);
  writer.liveliness_lease = std::chrono::milliseconds(25);
  const transport::TopicQos r = RecorderQos(writer, false);
  EXPECT_TRUE(r.reliable);
  EXPECT_TRUE(r.transient_local);
  EXPECT_GT(r.history_depth, 0);  // keep-last: never refuses a sample
  EXPECT_FALSE(r.deadline.has_value());
  EXPECT_FALSE(r.liveliness_lease.has_value());
  EXPECT_FALSE(RecorderQos(writer, true).reliable);
  EXPECT_EQ(DescribeQos(writer), "reliable,keep_all,transient_local,deadline=0.005s,lease=0.025s");
}

}  // namespace
}  // namespace imp::record
