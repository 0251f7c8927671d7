// The QoS file loader (runtime/qos_profile.h): the shipped file loads; errors name file, line,
// key and reason; values DDS cannot take are refused (regressions of tests/fuzz/fuzz_qos_config).

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "imp/contract/qos_profile.h"
#include "imp/error.h"

namespace imp::runtime {
namespace {

std::string ShippedQos() {
  std::ifstream in(
      std::string(IMP_DEFAULT_CONFIG).substr(0, std::string(IMP_DEFAULT_CONFIG).rfind('/')) +
      "/qos.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The error LoadQosProfile gives for `text` in `mode` ("" if none); the file's path in *path.
std::string QosError(const std::string& text, std::string* path,
                     contract::ClockMode mode = contract::ClockMode::kWall) {
  *path = ::testing::TempDir() + "/imp_qos_" +
          ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
  std::ofstream(*path) << text;
  try {
    contract::LoadQosProfile(*path, mode, 0.0025);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(QosConfig, ShippedFileLoadsInBothModes) {
  std::string path;
  EXPECT_EQ(QosError(ShippedQos(), &path, contract::ClockMode::kWall), "");
  EXPECT_EQ(QosError(ShippedQos(), &path, contract::ClockMode::kLockstep), "");
  const contract::QosProfile p = contract::LoadQosProfile(path, contract::ClockMode::kWall, 0.0025);
  EXPECT_EQ(p.periodic.deadline, std::chrono::nanoseconds(5'000'000));  // 2 periods
}

TEST(QosConfig, ErrorsNameFileLineAndKey) {
  const struct {
    const char* from;
    const char* to;
    const char* expect;
  } cases[] = {
      {"deadline_periods: 2", "deadline_periods: two",
       "wall.periodic.deadline_periods: expected a number"},
      {"history: 1, deadline", "histroy: 1, deadline", "unknown key 'histroy'"},
      // Regressions: 1e300 s overflowed the nanosecond conversion (undefined behaviour).
      {"deadline_periods: 2", "deadline_periods: 1e300", "must be positive and at most one day"},
      {"history: 1, deadline", "history: 100000, deadline", "must be in [0, 10000]"},
  };
  // The wall periodic line of the shipped file, 1-based.
  const std::string shipped = ShippedQos();
  const auto at = shipped.find("deadline_periods: 2");
  ASSERT_NE(at, std::string::npos);
  const std::string line =
      ":" + std::to_string(1 + std::count(shipped.begin(), shipped.begin() + at, '\n')) + ":";
  for (const auto& c : cases) {
    std::string path;
    const std::string m = QosError(Replace(shipped, c.from, c.to), &path);
    EXPECT_NE(m.find(path + line), std::string::npos) << m;  // the periodic line
    EXPECT_NE(m.find(c.expect), std::string::npos) << m;
  }
}

TEST(QosConfig, LockstepLeaseInSecondsIsBounded) {
  std::string path;
  const std::string m = QosError(Replace(ShippedQos(), "lease_s: 10.0", "lease_s: 1e12"), &path,
                                 contract::ClockMode::kLockstep);
  EXPECT_NE(m.find("lockstep.periodic.lease_s: must be in (0, 86400] s"), std::string::npos) << m;
}

// The setpoint stream is written a step ahead in lockstep: a keep-last history of 1 could drop a
// sample not yet delivered, so the loader refuses it (keep-all, 0, and 2 or more load).
TEST(QosConfig, LockstepPeriodicAheadKeepsAtLeastTwo) {
  const std::string shipped = ShippedQos();
  std::string path;
  // Without an entry of its own it is periodic's (so an override of periodic reaches it),
  // with the history raised to two in lockstep.
  ASSERT_EQ(shipped.find("\n  periodic_ahead:"), std::string::npos);  // no entry of its own
  ASSERT_EQ(QosError(shipped, &path, contract::ClockMode::kLockstep), "");
  const contract::QosProfile lockstep =
      contract::LoadQosProfile(path, contract::ClockMode::kLockstep, 0.0025);
  EXPECT_EQ(lockstep.periodic_ahead.history_depth, contract::kStepsAhead + 1);
  EXPECT_EQ(lockstep.periodic.history_depth, 1);
  EXPECT_EQ(lockstep.periodic_ahead.deadline, lockstep.periodic.deadline);
  EXPECT_EQ(lockstep.periodic_ahead.liveliness_lease, lockstep.periodic.liveliness_lease);
  const contract::QosProfile wall =
      contract::LoadQosProfile(path, contract::ClockMode::kWall, 0.0025);
  EXPECT_EQ(wall.periodic_ahead.history_depth, 1);
  EXPECT_EQ(wall.periodic_ahead.deadline, wall.periodic.deadline);
  // An entry of its own is taken as written, and refused below two in lockstep.
  const std::string lockstep_head = "lockstep:\n";
  ASSERT_NE(shipped.find(lockstep_head), std::string::npos);
  const auto with_entry = [&](const std::string& history) {
    return Replace(shipped, lockstep_head,
                   lockstep_head + "  periodic_ahead:\n    {reliable: true, " + history + "}\n");
  };
  const std::string m =
      QosError(with_entry("history: 1"), &path, contract::ClockMode::kWall);  // both checked
  EXPECT_NE(m.find("lockstep.periodic_ahead.history: must be 0 (keep all) or at least 2"),
            std::string::npos)
      << m;
  for (const char* ok : {"history: 0", "history: 3"}) {
    EXPECT_EQ(QosError(with_entry(ok), &path, contract::ClockMode::kLockstep), "") << ok;
  }
  EXPECT_EQ(contract::LoadQosProfile(path, contract::ClockMode::kLockstep, 0.0025)
                .periodic_ahead.history_depth,
            3);
}

}  // namespace
}  // namespace imp::runtime
