#include "force_sensor/force_sensor.h"

#include "imp/config_range.h"

namespace imp {

ForceSensorConfig LoadForceSensorConfig(const ConfigNode& n) {
  // device, stale_after_ms and netft: the device's keys, read by LoadFtDeviceConfig.
  n.AllowOnly({"bias_samples", "range", "device", "stale_after_ms", "netft"});
  ForceSensorConfig c;
  c.bias_samples = n.GetInt("bias_samples", c.bias_samples);
  if (c.bias_samples < 0) n["bias_samples"].Fail("must be >= 0");
  CheckRange(n, "bias_samples", c.bias_samples, {0, 1e6, "samples"});
  if (n.Has("range")) {
    const ConfigNode r = n["range"];
    if (!r.IsSequence() || r.size() != 6) r.Fail("expected 6 limits (fx, fy, fz, tx, ty, tz)");
    for (int i = 0; i < 6; ++i) {
      c.range(i) = r.At(i).AsDouble();
      if (c.range(i) <= 0) r.At(i).Fail("limits must be positive");
    }
    CheckRange(n, "range", c.range, {0, 1e5, "N or N·m"});
  }
  return c;
}

ForceSensorProcessor::ForceSensorProcessor(const ForceSensorConfig& config) : config_(config) {}

WrenchSample ForceSensorProcessor::Update(const Vec6& raw) {
  WrenchSample s;
  if (!raw.allFinite()) {
    s.in_range = false;
    s.bias_ready = collected_ >= config_.bias_samples;
    s.wrench = last_;
    return s;
  }
  s.in_range = (raw.cwiseAbs().array() <= config_.range.array()).all();
  if (collected_ < config_.bias_samples && s.in_range) {  // a free-space reading in range
    ++collected_;
    bias_ += (raw - bias_) / collected_;  // running mean
  }
  s.bias_ready = collected_ >= config_.bias_samples;
  s.wrench = raw - bias_;
  last_ = s.wrench;
  return s;
}

}  // namespace imp
