// What the driver makes of an RDT stream's order: loss, duplicates, reordering, status errors,
// its own re-start and a box that restarted, from the sequence numbers alone.

#include "force_sensor/rdt_stream.h"

#include <gtest/gtest.h>

namespace imp::rdt {
namespace {

Record R(std::uint32_t rdt, std::uint32_t ft, std::uint32_t status = 0) {
  Record r;
  r.rdt_sequence = rdt;
  r.ft_sequence = ft;
  r.status = status;
  return r;
}

TEST(RdtStream, AnOrderedStreamIsAllAccepted) {
  RdtStream s;
  for (std::uint32_t i = 1; i <= 100; ++i) EXPECT_EQ(s.Take(R(i, 1000 + i)), Verdict::kAccepted);
  EXPECT_EQ(s.counters().accepted, 100u);
  EXPECT_EQ(s.counters().lost + s.counters().duplicated + s.counters().reordered, 0u);
}

TEST(RdtStream, GapsAreLostIncludingTheStreamsFirstRecords) {
  RdtStream s;
  EXPECT_EQ(s.Take(R(3, 10)), Verdict::kAccepted);  // 1 and 2 never came
  EXPECT_EQ(s.Take(R(4, 11)), Verdict::kAccepted);
  EXPECT_EQ(s.Take(R(8, 15)), Verdict::kAccepted);  // 5, 6, 7 lost
  EXPECT_EQ(s.counters().lost, 5u);
}

TEST(RdtStream, ADuplicateIsRefusedOnceSeenWhereverItComes) {
  RdtStream s;
  s.Take(R(1, 1));
  s.Take(R(2, 2));
  EXPECT_EQ(s.Take(R(2, 2)), Verdict::kDuplicate);
  s.Take(R(3, 3));
  EXPECT_EQ(s.Take(R(1, 1)), Verdict::kDuplicate);
  EXPECT_EQ(s.counters().duplicated, 2u);
  EXPECT_EQ(s.counters().accepted, 3u);
}

TEST(RdtStream, ALateRecordIsRefusedAndFillsTheGapItLeft) {
  RdtStream s;
  s.Take(R(1, 1));
  s.Take(R(3, 3));  // 2 counted lost for now
  EXPECT_EQ(s.counters().lost, 1u);
  EXPECT_EQ(s.Take(R(2, 2)), Verdict::kLate);  // older than the one in use
  EXPECT_EQ(s.counters().lost, 0u);
  EXPECT_EQ(s.counters().reordered, 1u);
  EXPECT_EQ(s.Take(R(2, 2)), Verdict::kDuplicate);  // and a second copy of it is a duplicate
}

TEST(RdtStream, SequenceNumbersWrapAround) {
  RdtStream s;
  s.Take(R(0xFFFFFFFEu, 5));
  EXPECT_EQ(s.Take(R(0xFFFFFFFFu, 6)), Verdict::kAccepted);
  EXPECT_EQ(s.Take(R(0, 7)), Verdict::kAccepted);
  EXPECT_EQ(s.Take(R(2, 9)), Verdict::kAccepted);
  EXPECT_EQ(s.counters().lost, 1u);
  EXPECT_EQ(s.Take(R(0xFFFFFFFFu, 6)), Verdict::kDuplicate);
}

TEST(RdtStream, AStatusErrorBitMakesARecordUnusableButKeepsTheOrder) {
  RdtStream s(0x80000000u);
  s.Take(R(1, 1));
  EXPECT_EQ(s.Take(R(2, 2, 0x80000000u)), Verdict::kStatusError);
  EXPECT_EQ(s.Take(R(3, 3, 0x00000001u)), Verdict::kAccepted);  // outside the mask
  EXPECT_EQ(s.Take(R(2, 2, 0x80000000u)), Verdict::kDuplicate);
  EXPECT_EQ(s.counters().status_errors, 1u);
  EXPECT_EQ(s.counters().lost, 0u);
}

TEST(RdtStream, OurOwnReStartIsANewStreamNotARestartOfTheBox) {
  RdtStream s;
  for (std::uint32_t i = 1; i <= 500; ++i) s.Take(R(i, 1000 + i));
  s.NewStream();  // the box went quiet (a stall), the driver asked again
  EXPECT_EQ(s.Take(R(1, 1700)), Verdict::kAccepted);
  EXPECT_EQ(s.Take(R(2, 1701)), Verdict::kAccepted);
  EXPECT_EQ(s.counters().restarts, 0u);
  EXPECT_FALSE(s.TakeRestart());
  EXPECT_EQ(s.counters().lost, 0u);
}

TEST(RdtStream, ABoxThatRebootedCountsItsSamplesFromZeroAgain) {
  RdtStream s;
  for (std::uint32_t i = 1; i <= 500; ++i) s.Take(R(i, 1000 + i));
  s.NewStream();
  EXPECT_EQ(s.Take(R(1, 3)), Verdict::kAccepted);  // ft_sequence went back: power-up
  EXPECT_EQ(s.counters().restarts, 1u);
  EXPECT_TRUE(s.TakeRestart());
  EXPECT_FALSE(s.TakeRestart());
}

TEST(RdtStream, ASequenceFarBehindWithoutAReStartIsANewStreamToo) {
  RdtStream s;
  for (std::uint32_t i = 1; i <= 500; ++i) s.Take(R(i, 1000 + i));
  EXPECT_EQ(s.Take(R(1, 0)), Verdict::kAccepted);  // 499 back: beyond any reordering
  EXPECT_EQ(s.counters().restarts, 1u);
  EXPECT_EQ(s.Take(R(2, 1)), Verdict::kAccepted);
}

}  // namespace
}  // namespace imp::rdt
