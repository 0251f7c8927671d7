#pragma once
// Force-sensor step: raw F/T reading → bias removed, range checked wrench (Wrench payload).
//
// Process (components/force_sensor): runs on the sensor host at its own rate.
//   publishes Wrench; device: the F/T sensor (ATI Gamma, Table 2) or the plant's sensor model.

#include "imp/config_node.h"
#include "imp/signals.h"
#include "imp/types.h"

namespace imp {

struct ForceSensorConfig {
  int bias_samples = 0;  ///< Readings averaged at start-up (arm in free space) as the bias.
  Vec6 range = (Vec6() << 130, 130, 400, 10, 10, 10).finished();  ///< |limits| (Table 2).
};

ForceSensorConfig LoadForceSensorConfig(const ConfigNode& section);

/// Bias estimation and range check; allocation-free.
class ForceSensorProcessor {
 public:
  explicit ForceSensorProcessor(const ForceSensorConfig& config);
  /// While calibrating, the running mean is removed, so the output is already near zero. A
  /// non-finite reading is never used: it is flagged out of range and the last wrench is held.
  WrenchSample Update(const Vec6& raw);

 private:
  ForceSensorConfig config_;
  int collected_ = 0;
  Vec6 bias_ = Vec6::Zero();
  Vec6 last_ = Vec6::Zero();  ///< Last wrench published from a finite reading.
};

}  // namespace imp
