// The mailbox of a cycle input (runtime/mailbox.h): the newest sample, and the lockstep step
// match — the sample of step k found among the newest Depth although the writer, publishing a
// step ahead, has already sent k + 1; a sample further ahead than the ring holds is reported as
// a step missed, never taken for another step's.

#include "runtime/mailbox.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace imp::runtime {
namespace {

// A message with the header.seq the step match reads.
struct Sample {
  struct {
    std::uint64_t seq = 0;
  } header;
  double value = 0;
};

Sample Of(std::uint64_t seq) {
  Sample s;
  s.header.seq = seq;
  s.value = 10.0 * static_cast<double>(seq) + 0.5;
  return s;
}

// FindStepLocked under the box's lock, as a WaitFor predicate calls it.
template <std::size_t Depth>
StepLookup Find(Notifier& n, const Mailbox<Sample, Depth>& box, std::uint64_t seq,
                Arrived<Sample>* out) {
  std::lock_guard<std::mutex> lock(n.mutex());
  return box.FindStepLocked(seq, out);
}

TEST(Mailbox, EmptyHoldsNothingAndNoStepHasArrived) {
  Notifier n;
  Mailbox<Sample, 2> box(&n);
  Arrived<Sample> got;
  EXPECT_FALSE(box.LatestLocked().has_value());
  EXPECT_EQ(box.ArrivalLocked(), 0u);
  EXPECT_EQ(box.count(), 0u);
  EXPECT_EQ(Find(n, box, 0, &got), StepLookup::kNotYet);
}

TEST(Mailbox, NewestIsTheLastPutWhateverTheDepth) {
  Notifier n;
  Mailbox<Sample, 1> one(&n);
  Mailbox<Sample, 2> two(&n);
  for (std::uint64_t k = 0; k < 5; ++k) {
    one.Put(Of(k));
    two.Put(Of(k));
    ASSERT_TRUE(one.Latest() && two.Latest());
    EXPECT_EQ(one.Latest()->header.seq, k);
    EXPECT_EQ(two.Latest()->header.seq, k);
    EXPECT_EQ(two.count(), k + 1);
    EXPECT_GT(two.arrival_ns(), 0u);
  }
}

TEST(Mailbox, StepKIsFoundThoughTheWriterIsAlreadyAStepAhead) {
  Notifier n;
  Mailbox<Sample, 2> box(&n);
  // The lockstep pattern: setpoint k + 1 arrives before the cycle of step k has run, many times
  // round the ring.
  box.Put(Of(0));
  for (std::uint64_t k = 0; k < 100; ++k) {
    box.Put(Of(k + 1));
    Arrived<Sample> got;
    ASSERT_EQ(Find(n, box, k, &got), StepLookup::kFound) << k;
    EXPECT_EQ(got.sample.header.seq, k);
    EXPECT_EQ(got.sample.value, Of(k).value);
    EXPECT_GT(got.arrival_ns, 0u);
    ASSERT_EQ(Find(n, box, k + 1, &got), StepLookup::kFound) << k;
    EXPECT_EQ(got.sample.value, Of(k + 1).value);
    EXPECT_EQ(Find(n, box, k + 2, &got), StepLookup::kNotYet) << k;
  }
}

TEST(Mailbox, ASampleFurtherAheadThanTheRingIsAStepMissedNotAnotherStepsSample) {
  Notifier n;
  Mailbox<Sample, 2> box(&n);
  for (std::uint64_t k = 4; k <= 6; ++k) box.Put(Of(k));  // 6 is two ahead of 4: 4 overwritten
  Arrived<Sample> got;
  got.sample = Of(99);
  EXPECT_EQ(Find(n, box, 4, &got), StepLookup::kMissed);
  EXPECT_EQ(got.sample.header.seq, 99u);  // untouched
  EXPECT_EQ(Find(n, box, 5, &got), StepLookup::kFound);
  EXPECT_EQ(Find(n, box, 6, &got), StepLookup::kFound);
  EXPECT_EQ(Find(n, box, 7, &got), StepLookup::kNotYet);
}

TEST(Mailbox, AStepSkippedByTheWriterIsMissed) {
  Notifier n;
  Mailbox<Sample, 2> box(&n);
  box.Put(Of(3));
  box.Put(Of(5));
  Arrived<Sample> got;
  EXPECT_EQ(Find(n, box, 4, &got), StepLookup::kMissed);
  EXPECT_EQ(Find(n, box, 3, &got), StepLookup::kFound);
}

TEST(Mailbox, DepthOneFindsTheNewestStepOnly) {
  Notifier n;
  Mailbox<Sample, 1> box(&n);
  box.Put(Of(7));
  Arrived<Sample> got;
  EXPECT_EQ(Find(n, box, 7, &got), StepLookup::kFound);
  box.Put(Of(8));
  EXPECT_EQ(Find(n, box, 7, &got), StepLookup::kMissed);
  EXPECT_EQ(Find(n, box, 8, &got), StepLookup::kFound);
}

}  // namespace
}  // namespace imp::runtime
