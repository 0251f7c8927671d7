#pragma once
// The simulated rig run by imp_run (wall clock, PD, Fast DDS) through a device driver and its
// emulated box, for the tests of joint_device_system_test (udp_image) and netft_system_test
// (netft): one run's logs folder and JSON line, a count in a driver's summary line, the fault
// judge's verdict checked against the plant's ground truth. Header-only; the test target
// defines IMP_RUN_EXE, IMP_DEFAULT_CONFIG and IMP_DEFAULT_QOS.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>
#include <utility>

#include "command.h"

namespace imp::test {

/// The number under `key` of an imp_run JSON line (element `index` of an array); a test
/// failure naming the key if it is not there.
inline double RunNumber(const std::string& json, const std::string& key, int index = -1) {
  const double v = JsonNumber(json, key, index);
  if (std::isnan(v)) ADD_FAILURE() << "no " << key << " in " << json;
  return v;
}

/// The count `key=N` in the summary line of `log` that `line` (a regex) starts.
inline double SummaryCount(const std::string& log, const std::string& line,
                           const std::string& key) {
  std::smatch m;
  if (!std::regex_search(log, m, std::regex(line + "[^\n]* " + key + "=([0-9]+)"))) {
    ADD_FAILURE() << "no " << key << " in the summary of:\n" << log;
    return -1;
  }
  return std::stod(m[1]);
}

/// imp_run with one device's options (`device_options`, e.g. "--device netft"); logs of the
/// run on `domain` in TempDir()/NAME_DOMAIN.
class DeviceRuns {
 public:
  DeviceRuns(std::string name, std::string device_options)
      : name_(std::move(name)), options_(std::move(device_options)) {}

  std::string Logs(int domain) const {
    return ::testing::TempDir() + "/" + name_ + "_" + std::to_string(domain);
  }

  CommandResult Run(const std::string& args, int domain) const {
    Execute("mkdir -p " + Logs(domain));
    return Execute(std::string(IMP_RUN_EXE) + " --json --clock wall --law pd --vendor fastdds " +
                   options_ + " --logs " + Logs(domain) + " --domain " + std::to_string(domain) +
                   " " + args);
  }

  /// The log of `process` in the run on `domain`.
  std::string ReadLog(int domain, const std::string& process) const {
    return ReadText(Logs(domain) + "/pd_" + process + ".log");
  }

  /// The shipped configuration with a task of `duration_s`, as imp_run's --config and --qos.
  std::string ShortConfig(double duration_s) const {
    std::string text = ReadText(IMP_DEFAULT_CONFIG);
    text = std::regex_replace(text, std::regex("duration_s: [0-9.]+"),
                              "duration_s: " + std::to_string(duration_s));
    const std::string path = ::testing::TempDir() + "/" + name_ + "_short.yaml";
    std::ofstream(path) << text;
    return path + " --qos " + IMP_DEFAULT_QOS;
  }

  /// One run of a `duration_s` task with `args` (the box's faults, a re-arm); its JSON line
  /// ("" and a test failure if it did not end well). `at_s` >= 0: the faults' instant (seconds
  /// since the run command, the boxes' time base), marked for imp_run's judge by a no-op --at.
  std::string FaultRun(const std::string& args, int domain, double at_s = -1,
                       double duration_s = 2.0) const {
    const std::string marker = at_s >= 0 ? " --at " + std::to_string(at_s) + ":true" : "";
    const CommandResult r =
        Run("--config " + ShortConfig(duration_s) + " " + args + marker, domain);
    EXPECT_EQ(r.status, 0) << r.out;
    const auto runs = JsonLines(r.out);
    if (runs.size() != 1u) {
      ADD_FAILURE() << r.out;
      return "";
    }
    return runs[0];
  }

 private:
  std::string name_, options_;
};

/// The arm was held by `safe_by` for a reason containing `reason` (its `safe_by`_reason, e.g.
/// joint_io_reason) within `bound_periods` of h = 2.5 ms after the fault's instant, judged by
/// the plant's ground truth: the tool drops < 1 cm, |τ| within Table 1. imp_run carries out its
/// plan at 50 Hz, so its marker starts up to 20 ms after the box's fault began: the reaction
/// may appear to come that much early (and the bound is that much looser than it reads).
inline void ExpectHeldByGroundTruth(const std::string& j, const std::string& safe_by,
                                    const std::string& reason_key, const std::string& reason,
                                    double bound_periods) {
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(JsonText(j, "safe_by"), safe_by) << j;
  EXPECT_NE(JsonText(j, reason_key).find(reason), std::string::npos) << j;
  const double after_s = RunNumber(j, "fault_safe_after_s");
  std::printf("held by %s %.1f ms after the fault, drop %.2f mm, |tau| max %.1f / %.1f N·m\n",
              safe_by.c_str(), 1e3 * after_s, 1e3 * RunNumber(j, "fault_drop_m"),
              JsonNumber(j, "fault_tau_max_Nm", 0), JsonNumber(j, "fault_tau_max_Nm", 1));
  EXPECT_GE(after_s, -0.020) << j;
  EXPECT_LE(after_s, bound_periods * 0.0025) << j;
  EXPECT_LT(RunNumber(j, "fault_drop_m"), 0.01) << j;
  EXPECT_LE(JsonNumber(j, "fault_tau_max_Nm", 0), 150.0) << j;
  EXPECT_LE(JsonNumber(j, "fault_tau_max_Nm", 1), 15.0) << j;
}

}  // namespace imp::test
