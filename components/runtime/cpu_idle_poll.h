#pragma once
// Keeps every CPU out of its idle halt while a wall-clock run is under way.

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace imp::runtime {

/// One SCHED_IDLE thread pinned to each online CPU, spinning until destroyed: a CPU then never
/// executes HLT, so waking a real-time thread costs no exit from the idle state. On a virtual
/// machine a halted vCPU is woken by the host, which on this project's 2-vCPU rig delayed timer
/// wake-ups by 1–5 ms tens of times a minute (docs/qos.md). It is the user-space equivalent of
/// the kernel's `idle=poll`; SCHED_IDLE threads only run when nothing else wants the CPU.
class CpuIdlePoller {
 public:
  CpuIdlePoller();
  ~CpuIdlePoller();
  CpuIdlePoller(const CpuIdlePoller&) = delete;
  CpuIdlePoller& operator=(const CpuIdlePoller&) = delete;

  /// Number of CPUs being kept awake (threads running at SCHED_IDLE; 0 if none could).
  int cpus() const { return spinning_; }

 private:
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable ready_;
  int reported_ = 0, spinning_ = 0;  // guarded by mutex_ until the constructor returns
  std::vector<std::thread> threads_;
};

}  // namespace imp::runtime
