#include "udp_image_emulator/image_box.h"

#include <cmath>

namespace imp::tools {
namespace {

std::int32_t Counts(double value, double counts_per_unit) {
  const double v = std::round(value * counts_per_unit);
  return static_cast<std::int32_t>(std::fmax(-2147483648.0, std::fmin(2147483647.0, v)));
}

}  // namespace

ImageBox::ImageBox(const ImageBoxConfig& config) : config_(config), random_(config.faults.seed) {}

std::uint16_t ImageBox::ActiveFaults(double t_s) const {
  std::uint16_t f = 0;
  if (config_.faults.estop.ActiveAt(t_s)) f |= pi::kEstop;
  if (config_.faults.amp_fault.ActiveAt(t_s)) f |= pi::kAmpFault;
  if (config_.faults.encoder_error.ActiveAt(t_s)) f |= pi::kEncoder1Error;
  return f;
}

std::uint16_t ImageBox::status(double t_s) const {
  return static_cast<std::uint16_t>(latched_ | ActiveFaults(t_s) | (enabled_ ? pi::kEnabled : 0));
}

std::optional<ImageBox::Input> ImageBox::OnSample(double t_s, std::uint64_t plant_seq,
                                                  const JointReading& r) {
  ++counters_.samples;
  latched_ |= ActiveFaults(t_s);
  plant_seq_ = plant_seq;
  pi::InputFrame f;
  f.seq = ++seq_;
  f.echo = echo_;
  f.time_ns = static_cast<std::uint64_t>(std::llround(t_s * 1e9));
  f.status = static_cast<std::uint16_t>(status(t_s) | pi::kOperational);
  for (int i = 0; i < 2; ++i) f.position_counts[i] = Counts(r.q_rad[i], config_.counts_per_rad);
  if (r.qd_rad_s) {
    f.status |= pi::kVelocityValid;
    for (int i = 0; i < 2; ++i)
      f.velocity_counts_s[i] = Counts((*r.qd_rad_s)[i], config_.counts_per_rad);
  }
  if (config_.faults.stall.ActiveAt(t_s)) {
    ++counters_.stalled;
    return std::nullopt;
  }
  if (config_.faults.drop_percent > 0 && percent_(random_) < config_.faults.drop_percent) {
    ++counters_.dropped;
    return std::nullopt;
  }
  ++counters_.sent;
  last_sent_ = f.seq;
  return pi::Encode(f);
}

ImageBox::Input ImageBox::StatusFrame(double t_s) {
  ++counters_.status_frames;
  pi::InputFrame f;
  f.seq = 0;  // not a cycle: carries no sequence
  f.echo = echo_;
  f.time_ns = static_cast<std::uint64_t>(std::llround(t_s * 1e9));
  f.status = status(t_s);
  return pi::Encode(f);
}

std::optional<ImageBox::Torque> ImageBox::OnOutput(const std::uint8_t* data, std::size_t size,
                                                   double t_s) {
  const auto f = pi::DecodeOutput(data, size);
  if (!f) {
    ++counters_.bad_outputs;
    return std::nullopt;
  }
  ++counters_.outputs;
  echo_ = f->seq;
  last_output_s_ = t_s;
  const bool reset = (f->control & pi::kFaultReset) != 0;
  if (reset && !reset_was_set_) latched_ = ActiveFaults(t_s);  // a cause gone is cleared
  reset_was_set_ = reset;
  enabled_ = (f->control & pi::kEnable) != 0 && (latched_ & pi::kWatchdog) == 0;
  if (f->echo == 0 || !plant_seq_) return std::nullopt;  // a hello or a control word alone
  if (f->echo != last_sent_) {
    ++counters_.stale_outputs;  // the host answers an older frame: the setpoint it had stays
    return std::nullopt;
  }
  if (!enabled_) {
    // Amplifiers off: the drives' holding brakes hold the arm, and no setpoint reaches it (the
    // simulated drive brakes on that silence: plant.command_watchdog_s).
    ++counters_.disabled_outputs;
    return std::nullopt;
  }
  Torque t;
  t.plant_seq = *plant_seq_;
  t.tau_Nm = Vec2(f->torque_uNm[0] * pi::kTorqueUnitNm, f->torque_uNm[1] * pi::kTorqueUnitNm);
  return t;
}

void ImageBox::Tick(double t_s) {
  if (enabled_ && plant_seq_ && t_s - last_output_s_ > config_.watchdog_s) {
    latched_ |= pi::kWatchdog;
    enabled_ = false;
    ++counters_.watchdog_trips;
  }
}

}  // namespace imp::tools
