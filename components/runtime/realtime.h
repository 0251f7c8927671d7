#pragma once
// Real-time scheduling of a whole process, entered once its start-up is over.

#include <string>

namespace imp::runtime {

/// Best effort real-time set-up of this process: locks its memory (current and future pages),
/// then moves each of its threads at SCHED_OTHER to SCHED_FIFO at `priority`. Threads of another
/// policy keep theirs (the idle poller's SCHED_IDLE spinners, the stall probe's SCHED_FIFO 99);
/// threads made later inherit their creator's. Memory is locked first, at normal priority:
/// faulting in every page is the heaviest step, and at SCHED_FIFO it would keep a running loop's
/// threads of equal priority off the CPU. Returns what could not be done ("" if all was done);
/// never fails the process.
std::string MakeProcessRealtime(int priority);

}  // namespace imp::runtime
