#pragma once
// What the two emulated boxes' processes share (imp_netft_emulator, imp_udp_image_emulator):
// their common options (where the box serves, the seed of its random faults) and the faults'
// time base (wall seconds since the plant's first sample). Header-only: the processes link
// the runtime, the boxes' libraries do not.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "runtime/cli.h"
#include "runtime/periodic_clock.h"

namespace imp::tools {

/// An emulated box's address, port and fault seed from its command line.
struct BoxOptions {
  std::string bind;  ///< IPv4 address; "": the configuration's
  int port = 0;      ///< UDP port; 0: the configuration's
  int seed = 1;      ///< Seed of the probabilistic faults (--drop, …).
};

/// Adds --bind, --port and --seed to `app`; `keys` names the configuration keys the first two
/// default to ("force_sensor.netft.address" / "…port" → "force_sensor.netft").
inline void AddBoxOptions(CLI::App& app, BoxOptions& o, const std::string& keys) {
  app.add_option("--bind", o.bind, "IPv4 address to serve on (default " + keys + ".address)");
  app.add_option("--port", o.port, "UDP port (default " + keys + ".port)")
      ->check(runtime::IntIn(1, 65535));
  app.add_option("--seed", o.seed, "random seed of the probabilistic faults (default 1)")
      ->check(runtime::IntIn(0, 2147483647));
}

/// The faults' time base: seconds of CLOCK_MONOTONIC since Start() (the plant's first sample).
class BoxClock {
 public:
  /// The first call sets time 0; later ones do nothing.
  void Start() {
    if (first_ns_ == 0) first_ns_ = runtime::MonotonicNs();
  }
  bool started() const { return first_ns_ != 0; }
  /// Seconds since Start(); 0 before it.
  double t_s() const {
    return first_ns_ == 0 ? 0.0 : static_cast<double>(runtime::MonotonicNs() - first_ns_) * 1e-9;
  }

 private:
  std::uint64_t first_ns_ = 0;
};

}  // namespace imp::tools
