// imp_run's check of a lockstep recording: every per-step stream holds one message per step
// (StepStreamsShort), on a file written here with known counts.

#include "run/recording_check.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "imp/error.h"
#include "imp/mcap/writer.h"
#include "record/recording_gaps.h"

namespace imp::tools {
namespace {

// A recording of `steps` steps in which joint_io's JointState starts one step late and the
// plant's ground truth is absent; Diagnostics and ModeCommand are not per step.
std::string ShortRecording(std::uint64_t steps) {
  const std::string path =
      ::testing::TempDir() + "/step_streams_" + std::to_string(::getpid()) + ".mcap";
  mcap::Writer w(path, {});
  const std::uint8_t payload[4] = {0, 1, 0, 0};  // not decoded by the count
  for (const char* topic : {"imp/joint_state", "imp/joint_command", "imp/wrench",
                            "imp/cartesian_setpoint", "imp/controller_state", "sim/plant_joints",
                            "sim/plant_wrench", "sim/actuator_command", "imp/diagnostics"}) {
    const std::uint16_t ch = w.AddChannel(0, topic, "cdr", {});
    const std::uint64_t first = std::string(topic) == "imp/joint_state" ? 1 : 0;
    const std::uint64_t last = std::string(topic) == "imp/diagnostics" ? 1 : steps;
    for (std::uint64_t k = first; k < last; ++k)
      w.Write(ch, static_cast<std::uint32_t>(k), 1000 + k, 1000 + k, payload, sizeof payload);
  }
  w.AddChannel(0, "imp/mode_command", "cdr", {});
  w.Close();
  return path;
}

TEST(StepStreamsShort, NamesEveryPerStepStreamWithFewerMessagesThanSteps) {
  const std::string path = ShortRecording(5);
  EXPECT_EQ(record::MessagesPerTopic(path).at("imp/joint_state"), 4u);
  EXPECT_EQ(record::MessagesPerTopic(path).at("imp/diagnostics"), 1u);
  EXPECT_EQ(StepStreamsShort(path, 5),
            "imp/joint_state: 4 of 5 steps; sim/plant_truth: 0 of 5 steps; ");
  EXPECT_EQ(StepStreamsShort(path, 4), "sim/plant_truth: 0 of 4 steps; ");
  EXPECT_THROW(StepStreamsShort(path + ".absent", 5), Error);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace imp::tools
