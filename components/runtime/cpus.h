#pragma once
// The CPUs this process may run on, and pinning a thread to one (CpuIdlePoller, StallProbe).

#include <vector>

namespace imp::runtime {

/// The CPUs in this process's affinity mask, ascending (empty if it cannot be read).
std::vector<int> AllowedCpus();

/// Pins the calling thread to `cpu`; false if the kernel refused.
bool PinThisThreadTo(int cpu);

}  // namespace imp::runtime
