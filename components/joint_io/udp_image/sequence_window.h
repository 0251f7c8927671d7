#pragma once
// The order of a box's input frames by their 32-bit sequence: newer frames are used (a gap is
// counted lost), a duplicate or an older one is refused as late, a jump back by more than
// kRestartGap is the box restarting. Sequences are unwrapped into an increasing 64-bit count,
// which is what joint_io sees as the device's sample sequence.

#include <cstdint>
#include <optional>

namespace imp::pi {

class SequenceWindow {
 public:
  static constexpr std::int64_t kRestartGap = 1000;  ///< frames back: a new stream, not a late one

  /// The frame's unwrapped sequence if it is to be used; nullopt if refused (late, duplicate).
  std::optional<std::uint64_t> Accept(std::uint32_t seq);

  std::uint64_t lost() const { return lost_; }
  std::uint64_t late() const { return late_; }
  std::uint64_t restarts() const { return restarts_; }

 private:
  bool any_ = false;
  std::uint32_t last_ = 0;    ///< newest accepted, as on the wire
  std::uint64_t newest_ = 0;  ///< newest accepted, unwrapped (starts at 1)
  std::uint64_t lost_ = 0, late_ = 0, restarts_ = 0;
};

}  // namespace imp::pi
