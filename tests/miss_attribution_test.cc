// MissTimeline (a process's misses and when it noticed them), its file, and AttributeMisses
// (which of them the host's measured pauses explain).

#include "runtime/miss_attribution.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "imp/error.h"
#include "runtime/miss_timeline.h"

namespace imp::runtime {
namespace {

constexpr std::uint64_t kMs = 1000000;

std::string TempFile(const std::string& name, const std::string& text = "") {
  const std::string path = ::testing::TempDir() + "/" + name;
  if (!text.empty()) std::ofstream(path) << text;
  return path;
}

TEST(MissTimeline, EachIncreaseOfTheTotalIsOneEventWithItsCount) {
  MissTimeline t;
  t.Note(10, 0);
  t.Note(20, 2);
  t.Note(30, 2);
  t.Note(40, 5);
  ASSERT_EQ(t.events().size(), 2u);
  EXPECT_EQ(t.events()[0].t_ns, 20u);
  EXPECT_EQ(t.events()[0].count, 2u);
  EXPECT_EQ(t.events()[1].t_ns, 40u);
  EXPECT_EQ(t.events()[1].count, 3u);
  EXPECT_EQ(t.untimed(), 0u);
}

TEST(MissTimeline, PastItsCapacityMissesKeepTheirCountButLoseTheirTime) {
  MissTimeline t(2);
  for (std::uint64_t i = 1; i <= 5; ++i) t.Note(i * 100, i * 2);
  EXPECT_EQ(t.events().size(), 2u);
  EXPECT_EQ(t.untimed(), 6u);
}

TEST(MissTimeline, WrittenAndReadBackUnchanged) {
  MissTimeline t(1);
  t.Note(59280320028777, 1);
  t.Note(59280322537641, 4);
  const std::string path = TempFile("round_trip.misses");
  WriteMissTimeline(t, path);
  const MissFile f = ReadMissTimeline(path);
  ASSERT_EQ(f.events.size(), 1u);
  EXPECT_EQ(f.events[0].t_ns, 59280320028777u);
  EXPECT_EQ(f.events[0].count, 1u);
  EXPECT_EQ(f.untimed, 3u);
}

TEST(MissTimeline, ABadFileIsRefusedWithItsPathAndLine) {
  const auto refusal = [](const std::string& name, const std::string& text) {
    const std::string path = TempFile(name, text);
    try {
      ReadMissTimeline(path);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string head = "# imp miss timeline 1\n";
  EXPECT_NE(refusal("magic", "hello\n").find("magic:1: not a miss timeline"), std::string::npos);
  EXPECT_NE(refusal("negative", head + "-5 1\nuntimed 0\n").find("negative:2: expected"),
            std::string::npos);
  EXPECT_NE(refusal("zero", head + "5 0\nuntimed 0\n").find("zero:2:"), std::string::npos);
  EXPECT_NE(refusal("junk", head + "5 1 x\nuntimed 0\n").find("junk:2:"), std::string::npos);
  EXPECT_NE(refusal("backwards", head + "9 1\n5 1\nuntimed 0\n").find("backwards:3: time goes"),
            std::string::npos);
  EXPECT_NE(refusal("truncated", head + "5 1\n").find("truncated:2: truncated"), std::string::npos);
  EXPECT_NE(refusal("after", head + "untimed 0\n7 1\n").find("after:3: text after"),
            std::string::npos);
  EXPECT_NE(refusal("untimed", head + "untimed x\n").find("untimed:2: expected 'untimed N'"),
            std::string::npos);
  EXPECT_THROW(ReadMissTimeline(TempFile("absent.misses")), Error);
  EXPECT_THROW(WriteMissTimeline(MissTimeline{}, "/nonexistent-dir/x.misses"), Error);
}

TEST(RuleFor, PausesOfHalfAPeriodWithinTheDeadlineAndTwoPeriodsBefore) {
  const AttributionRule r = RuleFor(0.0025, 0.005, 0.0005);
  EXPECT_EQ(r.min_pause_ns, 1250000u);
  EXPECT_EQ(r.before_ns, 10 * kMs);
  EXPECT_EQ(r.after_ns, kMs / 2);
  EXPECT_THROW(RuleFor(0, 0.005, 0.0005), Error);
  EXPECT_THROW(RuleFor(0.0025, -1, 0.0005), Error);
  EXPECT_THROW(RuleFor(0.0025, 0.005, 1.0 / 0.0), Error);
}

// A loop at 400 Hz: pauses of >= 1.25 ms within 10 ms before a miss (0.5 ms after) explain it.
class Attribution : public ::testing::Test {
 protected:
  const AttributionRule rule = RuleFor(0.0025, 0.005, 0.0005);
  static MissEvent MissAt(std::uint64_t ms, std::uint64_t count = 1) { return {ms * kMs, count}; }
  // A pause of `length_ms` that ended at `end_ms`.
  static HostPause Pause(double end_ms, double length_ms, double queued_ms = 0) {
    return {static_cast<std::uint64_t>(end_ms * kMs), static_cast<std::uint64_t>(length_ms * kMs),
            static_cast<std::uint64_t>(queued_ms * kMs)};
  }
};

TEST_F(Attribution, APauseWithinTheWindowExplainsAndItsCountIsWeighed) {
  const MissAttribution a = AttributeMisses({MissAt(1000, 3)}, {Pause(995, 2)}, rule);
  EXPECT_EQ(a.timed, 3u);
  EXPECT_EQ(a.explained, 3u);
  EXPECT_EQ(a.unexplained(), 0u);
  EXPECT_TRUE(a.unexplained_ns.empty());
}

TEST_F(Attribution, APauseShorterThanHalfAPeriodExplainsNothing) {
  const MissAttribution a = AttributeMisses({MissAt(1000)}, {Pause(995, 1.2)}, rule);
  EXPECT_EQ(a.explained, 0u);
  ASSERT_EQ(a.unexplained_ns.size(), 1u);
  EXPECT_EQ(a.unexplained_ns[0], 1000 * kMs);
}

TEST_F(Attribution, APauseOutsideTheWindowExplainsNothing) {
  // Ended 10.5 ms before the miss; starts 0.6 ms after it.
  EXPECT_EQ(AttributeMisses({MissAt(1000)}, {Pause(989.5, 2)}, rule).explained, 0u);
  EXPECT_EQ(AttributeMisses({MissAt(1000)}, {Pause(1002.6, 2)}, rule).explained, 0u);
  // Just inside either edge.
  EXPECT_EQ(AttributeMisses({MissAt(1000)}, {Pause(990.1, 2)}, rule).explained, 1u);
  EXPECT_EQ(AttributeMisses({MissAt(1000)}, {Pause(1002.4, 2)}, rule).explained, 1u);
}

TEST_F(Attribution, ALongPauseAroundTheWholeWindowExplains) {
  // 30 ms from 980 to 1010: it starts before the window and ends after it.
  EXPECT_EQ(AttributeMisses({MissAt(1000)}, {Pause(1010, 30)}, rule).explained, 1u);
}

TEST_F(Attribution, PausesInAnyOrderAndAShortOneBesideALongOne) {
  // Unsorted; the short pause right at the miss does not count, the long one ending later,
  // sorted after it, does (its start is within the window).
  const MissAttribution a =
      AttributeMisses({MissAt(1000), MissAt(2000), MissAt(3000)},
                      {Pause(3100, 2), Pause(1000.2, 0.3), Pause(1001, 5), Pause(2500, 40)}, rule);
  EXPECT_EQ(a.timed, 3u);
  EXPECT_EQ(a.explained, 1u);
  ASSERT_EQ(a.unexplained_ns.size(), 2u);
  EXPECT_EQ(a.unexplained_ns[0], 2000 * kMs);
  EXPECT_EQ(a.unexplained_ns[1], 3000 * kMs);
}

TEST_F(Attribution, APauseSpentQueuedInThisKernelExplainsButIsToldApart) {
  // 50 ms of which 49.9 queued (the kernel's reserve for normal tasks), then one that woke late.
  const MissAttribution queued = AttributeMisses({MissAt(1000, 2)}, {Pause(1010, 50, 49.9)}, rule);
  EXPECT_EQ(queued.explained, 2u);
  EXPECT_EQ(queued.explained_queued, 2u);
  // Beside a pause whose wake-up came late itself, the miss is the machine's.
  const MissAttribution both =
      AttributeMisses({MissAt(1000, 2)}, {Pause(1010, 50, 49.9), Pause(998, 2, 0.1)}, rule);
  EXPECT_EQ(both.explained, 2u);
  EXPECT_EQ(both.explained_queued, 0u);
  // A queued time larger than the lateness (a reading across two wake-ups) counts as all queued.
  EXPECT_EQ(AttributeMisses({MissAt(1000)}, {Pause(999, 3, 4)}, rule).explained_queued, 1u);
}

TEST_F(Attribution, OnlyTheFirstUnexplainedTimesAreListed) {
  std::vector<MissEvent> misses;
  for (std::uint64_t i = 1; i <= 50; ++i) misses.push_back(MissAt(100 * i));
  const MissAttribution a = AttributeMisses(misses, {}, rule);
  EXPECT_EQ(a.unexplained(), 50u);
  ASSERT_EQ(a.unexplained_ns.size(), MissAttribution::kListed);
  EXPECT_EQ(a.unexplained_ns.back(), 100 * MissAttribution::kListed * kMs);
}

}  // namespace
}  // namespace imp::runtime
