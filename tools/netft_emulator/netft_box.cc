#include "netft_emulator/netft_box.h"

#include <cmath>

namespace imp::tools {

NetFtBox::NetFtBox(const BoxConfig& config) : config_(config), random_(config.faults.seed) {}

bool NetFtBox::Down(double t_s) const {
  const BoxFaults& f = config_.faults;
  return f.restart_at_s >= 0 && t_s >= f.restart_at_s && t_s < f.restart_at_s + f.restart_down_s;
}

bool NetFtBox::OnRequest(const std::uint8_t* data, std::size_t size, double t_s) {
  if (Down(t_s)) return false;  // rebooting: nobody listens
  const std::optional<rdt::Request> r = rdt::DecodeRequest(data, size);
  if (!r) {
    ++counters_.bad_requests;
    return false;
  }
  ++counters_.requests;
  switch (r->command) {
    case rdt::Command::kStop:
      streaming_ = false;
      break;
    case rdt::Command::kStartRealTime:
    case rdt::Command::kStartBuffered:  // answered one record per datagram, as real time
      streaming_ = true;
      rdt_sequence_ = 0;  // a new stream numbers its records from 1
      endless_ = r->sample_count == 0;
      remaining_ = r->sample_count;
      holding_ = false;
      break;
    case rdt::Command::kSetSoftwareBias:
      bias_ = last_counts_;
      ++counters_.biases;
      break;
  }
  return true;
}

void NetFtBox::OnSample(double t_s, const Vec6& wrench, std::vector<Datagram>* out) {
  out->clear();
  const BoxFaults& f = config_.faults;
  if (f.restart_at_s >= 0 && t_s >= f.restart_at_s && !restarted_) {
    restarted_ = true;  // power cycle: counters from zero, the client forgotten
    ++counters_.restarts;
    streaming_ = false;
    ft_sequence_ = 0;
    rdt_sequence_ = 0;
    bias_ = {};
    holding_ = false;
  }
  if (Down(t_s)) return;
  Vec6 reading = wrench;
  if (f.saturate.ActiveAt(t_s)) {
    for (int i = 0; i < 6; ++i) {
      reading(i) = std::copysign(1.05 * config_.full_scale(i), wrench(i));
    }
  }
  last_counts_ = rdt::ToCounts(reading, config_.calibration);
  const std::uint32_t ft = ft_sequence_++;
  if (!streaming_) return;
  if (f.stall.ActiveAt(t_s)) {
    ++counters_.stalled;
    return;
  }
  rdt::Record r;
  r.rdt_sequence = ++rdt_sequence_;
  r.ft_sequence = ft;
  r.status = f.error.ActiveAt(t_s) ? f.error_bits : 0;
  for (int i = 0; i < 6; ++i) {
    // The software bias is subtracted inside the box, in counts (wrapping as int32 does).
    r.counts[i] = static_cast<std::int32_t>(static_cast<std::uint32_t>(last_counts_[i]) -
                                            static_cast<std::uint32_t>(bias_[i]));
  }
  ++counters_.records;
  if (!endless_ && --remaining_ == 0) streaming_ = false;
  const Datagram d = rdt::EncodeRecord(r);
  if (f.drop_percent > 0 && percent_(random_) < f.drop_percent) {
    ++counters_.dropped;
    return;
  }
  if (f.reorder_percent > 0 && !holding_ && percent_(random_) < f.reorder_percent) {
    holding_ = true;  // goes out after the next record
    held_ = d;
    ++counters_.reordered;
    return;
  }
  out->push_back(d);
  if (f.duplicate_percent > 0 && percent_(random_) < f.duplicate_percent) {
    out->push_back(d);
    ++counters_.duplicated;
  }
  if (holding_) {
    out->push_back(held_);
    holding_ = false;
  }
  counters_.sent += out->size();
}

}  // namespace imp::tools
