#pragma once
// A one-line progress bar with the estimated time left, redrawn in place on a terminal.

#include <chrono>
#include <cstdio>

namespace imp::tools {

/// "[#####.....]  12/40  30 %  elapsed 3 s  ETA 7 s" on `out` (stderr), rate from the elapsed
/// time so far; Update() redraws at most every 0.2 s and always for the last task.
class ProgressBar {
 public:
  explicit ProgressBar(std::FILE* out);
  void Update(size_t done, size_t total);

 private:
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool finished_ = false;
};

}  // namespace imp::tools
