#pragma once

// Helpers for the transport tests: vendors and vendor pairs, a thread-safe sample collector, and
// sample factories and exact comparisons for every message type (through msg::StructTraits, so a
// member added to the IDL is filled and compared without editing the tests).

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <string>
#include <type_traits>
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

/// Each vendor once, for tests that run on one participant or one vendor at a time.
inline std::vector<Vendor> AllVendors() { return {Vendor::kFastDds, Vendor::kCyclone}; }

inline std::string VendorName(const ::testing::TestParamInfo<Vendor>& info) {
  return std::string(ToString(info.param));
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

/// A double that exercises every byte: varies with i and field, includes -0 and sub-normals.
double AwkwardDouble(int i, int field);

namespace detail {

template <class T, class = void>
struct IsStruct : std::false_type {};
template <class T>
struct IsStruct<T, std::void_t<decltype(msg::StructTraits<T>::kFields)>> : std::true_type {};

template <class T>
struct IsArray : std::false_type {};
template <class T, std::size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};

/// Fills one member from sample number i and the member's running index: every byte of an
/// integer varies, doubles include -0, sub-normals and huge values, strings run up to their bound,
/// enums take each of their values.
template <class M>
void Fill(M& m, int i, int& field, std::size_t max_length) {
  ++field;
  if constexpr (IsStruct<M>::value) {
    msg::ForEachField<M>([&](const auto& f) { Fill(m.*f.member, i, field, f.max_length); });
  } else if constexpr (IsArray<M>::value) {
    for (auto& e : m) Fill(e, i, field, 0);
  } else if constexpr (std::is_same_v<M, std::string>) {
    m = FilledString(static_cast<std::size_t>(i + field) % (max_length + 1), i + field);
  } else if constexpr (std::is_same_v<M, bool>) {
    m = (i + field) % 2 == 1;
  } else if constexpr (std::is_floating_point_v<M>) {
    m = static_cast<M>(AwkwardDouble(i, field));
  } else if constexpr (std::is_enum_v<M>) {  // a valid enumerator: Cyclone refuses any other
    m = static_cast<M>(static_cast<std::size_t>(i + field) % msg::EnumTraits<M>::kNames.size());
  } else {
    static_assert(std::is_integral_v<M>);
    const std::uint64_t pattern =
        0xA5C3F00DBABE1234ULL ^ (static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ULL +
                                 static_cast<std::uint64_t>(field) * 0x100000001B3ULL);
    m = static_cast<M>(pattern);
  }
}

template <class M>
void ExpectSameMember(const M& a, const M& b, const std::string& what) {
  if constexpr (IsStruct<M>::value) {
    msg::ForEachField<M>(
        [&](const auto& f) { ExpectSameMember(a.*f.member, b.*f.member, what + "." + f.name); });
  } else if constexpr (IsArray<M>::value) {
    for (std::size_t k = 0; k < a.size(); ++k) {
      ExpectSameMember(a[k], b[k], what + "[" + std::to_string(k) + "]");
    }
  } else if constexpr (std::is_floating_point_v<M>) {
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << what << ": " << a << " vs " << b;
  } else {
    EXPECT_EQ(a, b) << what;
  }
}

}  // namespace detail

/// Sample number i of message (or struct) type T: every member set, none left at its default.
template <class T>
T MakeSample(int i) {
  T value{};
  int field = 0;
  detail::Fill(value, i, field, 0);
  return value;
}

/// Expects every member of a and b to be equal (doubles bit for bit), naming the one that is not.
template <class T>
void ExpectSame(const T& a, const T& b) {
  detail::ExpectSameMember(a, b, msg::StructTraits<T>::kTypeName);
}

}  // namespace imp::transport::testing
