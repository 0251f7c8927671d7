#pragma once

// Helpers for the transport tests: vendor pairs, a thread-safe sample collector, sample factories
// and exact field comparisons.

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include "imp/transport/transport.h"

namespace imp::transport::testing {

using namespace std::chrono_literals;

/// Generous bound for discovery and delivery on a loaded machine; never a sleep.
inline constexpr std::chrono::seconds kWait{15};

/// Writer vendor, reader vendor and the DDS domain offset of one test instance.
struct VendorPair {
  Vendor writer;
  Vendor reader;
  int domain_offset;
};

inline std::vector<VendorPair> AllPairs() {
  return {{Vendor::kFastDds, Vendor::kFastDds, 0},
          {Vendor::kCyclone, Vendor::kCyclone, 1},
          {Vendor::kFastDds, Vendor::kCyclone, 2},
          {Vendor::kCyclone, Vendor::kFastDds, 3}};
}

inline std::string PairName(const ::testing::TestParamInfo<VendorPair>& info) {
  return std::string(ToString(info.param.writer)) + "_to_" +
         std::string(ToString(info.param.reader));
}

inline ParticipantConfig Config(Vendor vendor, int domain_id, const std::string& name) {
  ParticipantConfig config;
  config.vendor = vendor;
  config.domain_id = domain_id;
  config.name = name;
  return config;
}

/// Collects samples delivered by a reader callback and lets the test wait for a count.
template <class T>
class Collector {
 public:
  void Add(const T& sample) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      samples_.push_back(sample);
    }
    changed_.notify_all();
  }

  /// Waits until at least `count` samples arrived; returns a copy of all samples so far.
  std::vector<T> WaitFor(std::size_t count, std::chrono::nanoseconds timeout = kWait) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, timeout, [&] { return samples_.size() >= count; });
    return samples_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<T> samples_;
};

/// header.source of warm-up samples, which the tests filter out.
inline constexpr const char* kWarmupSource = "warmup";

/// Cyclone starts a volatile reader matched to a non-Cyclone reliable writer at the writer's
/// most recent sample once it sees the first heartbeat, so samples written right after matching
/// may be skipped (documented in Cyclone's proxy-writer matching code). Writing warm-up samples
/// until one arrives proves the reader is in sync; the same is harmless for the other pairs.
template <class T>
bool WarmUp(Writer<T>& writer, Collector<T>& warmups, T probe) {
  probe.header.source = kWarmupSource;
  const auto give_up = std::chrono::steady_clock::now() + kWait;
  while (std::chrono::steady_clock::now() < give_up) {
    writer.Write(probe);
    if (!warmups.WaitFor(1, 20ms).empty()) return true;
  }
  return false;
}

/// A string of exactly `length` characters derived from `seed`.
std::string FilledString(std::size_t length, int seed);

msg::Header MakeHeader(int i);
msg::JointState MakeJointState(int i);
msg::JointCommand MakeJointCommand(int i);
msg::Wrench MakeWrench(int i);
msg::CartesianSetpoint MakeCartesianSetpoint(int i);
msg::ControllerState MakeControllerState(int i);
msg::ModeCommand MakeModeCommand(int i);
msg::Diagnostics MakeDiagnostics(int i);

void ExpectSame(const msg::JointState& a, const msg::JointState& b);
void ExpectSame(const msg::JointCommand& a, const msg::JointCommand& b);
void ExpectSame(const msg::Wrench& a, const msg::Wrench& b);
void ExpectSame(const msg::CartesianSetpoint& a, const msg::CartesianSetpoint& b);
void ExpectSame(const msg::ControllerState& a, const msg::ControllerState& b);
void ExpectSame(const msg::ModeCommand& a, const msg::ModeCommand& b);
void ExpectSame(const msg::Diagnostics& a, const msg::Diagnostics& b);

}  // namespace imp::transport::testing
