// The AnswerBook that tells joint_io whether one JointState got one answer: duplicates are one
// answer, two different ones a conflict (two writers, or one writer twice), a refused answer is
// no evidence, a writer that answered recently is waited for, and a different answer that comes
// after the cycle was judged is a late conflict.

#include "joint_io/answer_book.h"

#include <gtest/gtest.h>

#include <cmath>

namespace imp {
namespace {

const WriterId kController{1};
const WriterId kIntruder{2};

BookedAnswer From(const WriterId& writer, std::uint64_t seq, double tau0,
                  const std::string& source = "impedance_controller") {
  BookedAnswer a;
  a.writer = writer;
  a.answered_seq = seq;
  a.answered_stamp_ns = seq * 2500000;
  a.tau_Nm = Vec2(tau0, 1.0);
  a.source = source;
  return a;
}

const auto kAcceptAll = [](const CommandView&) { return true; };
const auto kLateAll = [](const CommandView& c, std::uint64_t, std::uint64_t) {
  return c.tau_Nm.allFinite();
};
const auto kFromController = [](const CommandView& c) {
  return *c.source == "impedance_controller";
};

TEST(AnswerBook, OneAnswerIsCompleteAndJudgedAsThatAnswer) {
  AnswerBook book;
  EXPECT_FALSE(book.Complete(7, kAcceptAll));
  book.Record(From(kController, 7, 3.0));
  EXPECT_TRUE(book.Complete(7, kAcceptAll));
  const AnswersTo v = book.Judge(7, kLateAll);
  ASSERT_TRUE(v.answer);
  EXPECT_EQ(v.answer->tau_Nm(0), 3.0);
  EXPECT_FALSE(v.conflict);
  EXPECT_EQ(v.late_conflicts, 0u);
}

TEST(AnswerBook, ADuplicateIsOneAnswerTwoDifferentOnesAConflict) {
  AnswerBook book;
  book.Record(From(kController, 1, 3.0));
  book.Record(From(kController, 1, 3.0));  // delivered twice
  ASSERT_TRUE(book.Complete(1, kAcceptAll));
  EXPECT_FALSE(book.Judge(1, kLateAll).conflict);

  book.Record(From(kController, 2, 3.0));
  book.Record(From(kIntruder, 2, -150.0));
  ASSERT_TRUE(book.Complete(2, kAcceptAll));
  const AnswersTo v = book.Judge(2, kLateAll);
  EXPECT_TRUE(v.conflict);
  EXPECT_FALSE(v.answer) << "neither answer is offered for use";
  EXPECT_EQ(v.first, kController);
  EXPECT_EQ(v.second, kIntruder);

  AnswerBook alone;  // one writer, two torques
  alone.Record(From(kController, 3, 3.0));
  alone.Record(From(kController, 3, 4.0));
  ASSERT_TRUE(alone.Complete(3, kAcceptAll));
  const AnswersTo twice = alone.Judge(3, kLateAll);
  EXPECT_TRUE(twice.conflict);
  EXPECT_EQ(twice.first, twice.second);
}

TEST(AnswerBook, ARefusedAnswerIsNoEvidenceOfAConflict) {
  AnswerBook book;
  book.Record(From(kIntruder, 5, -150.0, "someone_else"));
  EXPECT_FALSE(book.Complete(5, kFromController));
  book.Record(From(kController, 5, 3.0));
  ASSERT_TRUE(book.Complete(5, kFromController));
  const AnswersTo v = book.Judge(5, kLateAll);
  EXPECT_FALSE(v.conflict);
  ASSERT_TRUE(v.answer);
  EXPECT_EQ(v.answer->writer, kController);
}

TEST(AnswerBook, AWriterThatAnsweredRecentlyIsWaitedFor) {
  AnswerBook book;
  book.Record(From(kController, 1, 3.0));
  book.Record(From(kIntruder, 1, 3.0));  // agrees: no conflict, but now a known answerer
  ASSERT_TRUE(book.Complete(1, kAcceptAll));
  EXPECT_FALSE(book.Judge(1, kLateAll).conflict);
  book.Record(From(kController, 2, 3.5));
  EXPECT_FALSE(book.Complete(2, kAcceptAll)) << "the other writer answered cycle 1";
  EXPECT_TRUE(book.Answered(2));
  book.Record(From(kIntruder, 2, -150.0));
  ASSERT_TRUE(book.Complete(2, kAcceptAll));
  EXPECT_TRUE(book.Judge(2, kLateAll).conflict);
  // Silent for kActiveCycles JointStates: no longer waited for.
  const std::uint64_t later = 2 + AnswerBook::kActiveCycles + 1;
  book.Record(From(kController, later, 3.0));
  EXPECT_TRUE(book.Complete(later, kAcceptAll));
}

TEST(AnswerBook, ADifferentAnswerAfterTheVerdictIsALateConflict) {
  AnswerBook book;
  book.Record(From(kController, 9, 3.0));
  ASSERT_TRUE(book.Complete(9, kAcceptAll));
  ASSERT_TRUE(book.Judge(9, kLateAll).answer);
  book.Record(From(kController, 9, 3.0));   // a duplicate: nothing
  book.Record(From(kIntruder, 9, -150.0));  // too late for cycle 9
  book.Record(From(kController, 10, 3.1));
  ASSERT_TRUE(book.Complete(10, kAcceptAll));
  const AnswersTo v = book.Judge(10, kLateAll);
  EXPECT_FALSE(v.conflict);
  EXPECT_EQ(v.late_conflicts, 1u);
  EXPECT_EQ(v.first, kController);
  EXPECT_EQ(v.second, kIntruder);
  book.Record(From(kController, 11, 3.2));
  ASSERT_TRUE(book.Complete(11, kAcceptAll));
  EXPECT_EQ(book.Judge(11, kLateAll).late_conflicts, 0u) << "counted once";
  // A late answer that fails the screen (here: NaN) is refused, not a conflict.
  book.Record(From(kIntruder, 11, NAN));
  const AnswersTo refused = book.Judge(12, kLateAll);
  EXPECT_EQ(refused.late_conflicts, 0u);
  EXPECT_EQ(refused.late_refused, 1u);
}

}  // namespace
}  // namespace imp
