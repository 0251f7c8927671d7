#include "joint_io/answer_book.h"

namespace imp {

bool BookedAnswer::SameAs(const BookedAnswer& o) const {
  return answered_seq == o.answered_seq && answered_stamp_ns == o.answered_stamp_ns &&
         tau_Nm(0) == o.tau_Nm(0) && tau_Nm(1) == o.tau_Nm(1) && source == o.source;
}

void AnswerBook::Record(const BookedAnswer& a) {
  Entry& e = entries_[static_cast<std::size_t>(next_)];
  next_ = (next_ + 1) % kCapacity;
  e.answer = a;  // assignment reuses the string's capacity
  e.used = true;
  e.judged = false;
  e.accepted = false;
  // Too late for its cycle: judged with the next verdict, against what was applied.
  e.late = judged_seq_ && a.answered_seq == *judged_seq_;
}

bool AnswerBook::Complete(std::uint64_t seq, const std::function<int(const CommandView&)>& screen) {
  for (Entry& e : entries_) {
    if (!e.used || e.judged || e.late) continue;
    e.judged = true;
    const int verdict = screen(e.answer.View());
    e.accepted = verdict != 0 && e.answer.answered_seq == seq;
    e.invalid = verdict == 2;
    if (e.accepted) NoteWriter(e.answer.writer, seq);
  }
  if (!Answered(seq)) return false;
  for (const WriterSeen& w : writers_) {
    if (w.used && w.last_seq + kActiveCycles >= seq && !AnsweredBy(w.id, seq)) return false;
  }
  return true;
}

bool AnswerBook::Answered(std::uint64_t seq) const {
  for (const Entry& e : entries_) {
    if (e.used && e.accepted && e.answer.answered_seq == seq) return true;
  }
  return false;
}

AnswersTo AnswerBook::Judge(std::uint64_t seq, const LateScreen& late_screen) {
  AnswersTo r;
  std::optional<WriterId> late_writer;
  for (Entry& e : entries_) {
    if (!e.used || !e.late || e.judged) continue;
    e.judged = true;
    // A second answer to the JointState judged before, in the applied answer's name: refused
    // like any other if it fails the screen, else a conflict found afterwards.
    if (!applied_ || e.answer.SameAs(*applied_)) continue;
    if (!late_screen(e.answer.View(), applied_->answered_seq, applied_->answered_stamp_ns)) {
      ++r.late_refused;
    } else {
      ++r.late_conflicts;
      late_writer = e.answer.writer;
    }
  }
  for (const Entry& e : entries_) {
    if (!e.used || !e.accepted || e.answer.answered_seq != seq) continue;
    if (!r.answer) {
      r.answer = e.answer;
    } else if (!e.answer.SameAs(*r.answer) && !r.conflict) {
      r.conflict = true;
      r.first = r.answer->writer;
      r.second = e.answer.writer;
    }
  }
  // An invalid answer is refused for what it is (non-finite, out of range), whatever else came.
  for (const Entry& e : entries_) {
    if (e.used && e.accepted && e.invalid && e.answer.answered_seq == seq) {
      r.answer = e.answer;
      r.conflict = false;
      break;
    }
  }
  if (late_writer && !r.conflict) {
    r.first = applied_->writer;
    r.second = *late_writer;
  }
  if (r.conflict) r.answer.reset();
  judged_seq_ = seq;
  applied_ = r.answer;
  return r;
}

void AnswerBook::NoteWriter(const WriterId& id, std::uint64_t seq) {
  for (WriterSeen& w : writers_) {
    if (w.used && w.id == id) {
      w.last_seq = std::max(w.last_seq, seq);
      return;
    }
  }
  WriterSeen& w = writers_[static_cast<std::size_t>(next_writer_)];
  next_writer_ = (next_writer_ + 1) % kWriters;
  w = WriterSeen{id, seq, true};
}

bool AnswerBook::AnsweredBy(const WriterId& id, std::uint64_t seq) const {
  for (const Entry& e : entries_) {
    if (e.used && e.judged && e.answer.writer == id && e.answer.answered_seq == seq) return true;
  }
  return false;
}

}  // namespace imp
