#include "design/progress_bar.h"

#include <string>

namespace imp::tools {

ProgressBar::ProgressBar(std::FILE* out)
    : out_(out), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void ProgressBar::Update(size_t done, size_t total) {
  const auto now = std::chrono::steady_clock::now();
  if (finished_ || (done < total && done > 0 && now - last_draw_ < std::chrono::milliseconds(200)))
    return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  constexpr int kWidth = 30;
  const double share = total == 0 ? 1.0 : static_cast<double>(done) / total;
  const int filled = static_cast<int>(share * kWidth);
  const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
  char eta[32] = "ETA --";
  if (done > 0) std::snprintf(eta, sizeof eta, "ETA %.0f s", elapsed / done * (total - done));
  std::fprintf(out_, "\r[%s] %zu/%zu %3.0f %%  elapsed %.0f s  %s   ", bar.c_str(), done, total,
               100.0 * share, elapsed, eta);
  if (done == total) {
    std::fputc('\n', out_);
    finished_ = true;
  }
  std::fflush(out_);
}

}  // namespace imp::tools
