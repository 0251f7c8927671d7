#include "joint_io/udp_image/sequence_window.h"

namespace imp::pi {

std::optional<std::uint64_t> SequenceWindow::Accept(std::uint32_t seq) {
  if (!any_) {
    any_ = true;
    last_ = seq;
    newest_ = 1;
    return newest_;
  }
  // The signed distance on the 32-bit circle, so that a wrap-around is one step forward.
  const auto diff = static_cast<std::int64_t>(static_cast<std::int32_t>(seq - last_));
  if (diff <= 0 && diff > -kRestartGap) {
    ++late_;
    return std::nullopt;
  }
  if (diff < 0) {
    ++restarts_;  // the box counts again from its power-up: the stream goes on from here
    last_ = seq;
    return ++newest_;
  }
  lost_ += static_cast<std::uint64_t>(diff - 1);
  last_ = seq;
  newest_ += static_cast<std::uint64_t>(diff);
  return newest_;
}

}  // namespace imp::pi
