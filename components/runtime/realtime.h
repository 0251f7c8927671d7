#pragma once
// Real-time scheduling of a process, entered before it starts its middleware.

#include <string>

namespace imp::runtime {

/// Best effort real-time set-up: locks the process's memory (current and future pages) and
/// moves the calling thread to SCHED_FIFO at `priority`. Threads made afterwards inherit it (the
/// middleware's, when called before the participant exists); threads made before keep their
/// policy (the log writer stays SCHED_OTHER, off the control path). Returns what could not be
/// done ("" if all was done); never fails the process.
std::string MakeProcessRealtime(int priority);

}  // namespace imp::runtime
