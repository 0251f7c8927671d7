#pragma once
// Keeps every CPU out of its idle halt while a wall-clock run is under way.

#include <atomic>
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

  /// Number of CPUs being kept awake (0 if the threads could not be started).
  int cpus() const { return static_cast<int>(threads_.size()); }

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

}  // namespace imp::runtime
