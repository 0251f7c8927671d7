#pragma once
// The JointCommands that answer joint_io's recent JointStates, with their writers. The contract
// is one answer per JointState; two different answers to one JointState (two writers, or one
// writer twice with other torques) are a conflict, and joint_io applies neither
// (docs/safety.md, "Conflicting answers"). The book is filled on the middleware thread and read
// by the cycle thread, both under the process's notifier lock; it has no DDS in it.

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "joint_io/safety_monitor.h"

namespace imp {

/// A writer's RTPS GUID (16 bytes), as the transport reports it.
using WriterId = std::array<std::uint8_t, 16>;

/// One JointCommand as the book keeps it.
struct BookedAnswer {
  WriterId writer{};
  std::uint64_t answered_seq = 0;
  std::uint64_t answered_stamp_ns = 0;
  Vec2 tau_Nm = Vec2::Zero();
  std::string source;
  CommandView View() const { return {answered_seq, answered_stamp_ns, tau_Nm, &source}; }
  /// The same command (a duplicate delivery, or two writers in perfect agreement).
  bool SameAs(const BookedAnswer& o) const;
};

/// What the book says about the answers to one JointState.
struct AnswersTo {
  std::optional<BookedAnswer> answer;  ///< The one accepted answer (none: missed or refused).
  bool conflict = false;               ///< Two different accepted answers to this JointState.
  /// Answers to earlier JointStates that differ from the one applied there (arrived too late to
  /// be judged in their cycle): a conflict found afterwards.
  std::uint64_t late_conflicts = 0;
  std::uint64_t late_refused = 0;  ///< Late answers refused by the screen.
  WriterId first{}, second{};  ///< Conflict: the two writers (the same one if it answered twice).
};

/// Recent answers by writer; allocation-free once its strings have grown.
class AnswerBook {
 public:
  static constexpr int kCapacity = 16;  ///< Answers kept (a few writers over a few cycles).
  static constexpr int kWriters = 4;    ///< Writers whose last answer is remembered.
  /// A writer that answered one of the last kActiveCycles JointStates is waited for.
  static constexpr std::uint64_t kActiveCycles = 3;

  /// Middleware thread: one arriving JointCommand.
  void Record(const BookedAnswer& a);

  /// Cycle thread, while waiting for the answers to JointState `seq`: screens each new answer
  /// with `screen` (false: refused, as stale or foreign — an answer to another JointState is
  /// stale; a refused one is no evidence of a conflict) and says whether the wait may end: an
  /// accepted answer is in and every writer that answered recently has answered `seq` too.
  /// `screen` returns 0 (refused), 1 (accepted) or 2 (accepted but invalid — non-finite or out
  /// of range —, which JointIoCycle::Answer refuses with its own reason: it is offered for use,
  /// not counted as a conflict).
  bool Complete(std::uint64_t seq, const std::function<int(const CommandView&)>& screen);
  /// True once an accepted answer to `seq` is in (the wait may end after a grace period).
  bool Answered(std::uint64_t seq) const;

  /// Screens an answer that came after its JointState (seq, stamp) was judged.
  using LateScreen =
      std::function<bool(const CommandView&, std::uint64_t seq, std::uint64_t stamp)>;
  /// The verdict on JointState `seq` (after Complete or the deadline); first the answers to the
  /// JointState judged before it that came too late: one that passes `late_screen` and differs
  /// from what was applied there is a late conflict, one that does not is refused (counted in
  /// late_refused). Remembers what it offers for use, for the next verdict.
  AnswersTo Judge(std::uint64_t seq, const LateScreen& late_screen);

 private:
  struct Entry {
    BookedAnswer answer;
    bool used = false;      ///< Slot holds an answer.
    bool judged = false;    ///< Screened (for its own JointState) or checked as a late one.
    bool accepted = false;  ///< Passed the screen.
    bool late = false;      ///< Answers the JointState already judged when it came.
    bool invalid = false;   ///< Accepted, but Answer will refuse it (non-finite, out of range).
  };
  struct WriterSeen {
    WriterId id{};
    std::uint64_t last_seq = 0;
    bool used = false;
  };
  void NoteWriter(const WriterId& id, std::uint64_t seq);
  bool AnsweredBy(const WriterId& id, std::uint64_t seq) const;

  std::array<Entry, kCapacity> entries_{};
  int next_ = 0;
  std::array<WriterSeen, kWriters> writers_{};
  int next_writer_ = 0;
  // The last JointState judged and what was applied to it, for late answers.
  std::optional<std::uint64_t> judged_seq_;
  std::optional<BookedAnswer> applied_;
};

}  // namespace imp
