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
  // Too late for its cycle: an answer to the JointState last judged that differs from what was
  // applied there, in the applied one's name, is a second answer all the same.
  if (judged_seq_ && a.answered_seq == *judged_seq_) {
    e.judged = true;
    if (applied_ && a.source == applied_->source && !a.SameAs(*applied_)) {
      ++late_conflicts_;
      late_first_ = applied_->writer;
      late_second_ = a.writer;
    }
  }
}

bool AnswerBook::Complete(std::uint64_t seq,
                          const std::function<bool(const CommandView&)>& screen) {
  for (Entry& e : entries_) {
    if (!e.used || e.judged || e.answer.answered_seq != seq) continue;
    e.judged = true;
    e.accepted = screen(e.answer.View());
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

AnswersTo AnswerBook::Judge(std::uint64_t seq) {
  AnswersTo r;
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
  if (r.conflict) r.answer.reset();
  r.late_conflicts = late_conflicts_;
  if (late_conflicts_ > 0 && !r.conflict) {
    r.first = late_first_;
    r.second = late_second_;
  }
  late_conflicts_ = 0;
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
