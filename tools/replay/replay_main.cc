// imp_replay: publishes an MCAP recording back onto DDS (docs/recording.md).
//
// Publishes   every recorded topic of the --allow/--block selection, with its qos.yaml class;
//             with --arm also imp/mode_command (ModeCommand kRun to "*").
// Subscribes  with --lockstep or --compare: imp/joint_command (JointCommand) and
//             imp/controller_state (ControllerState), to pace on and judge a fresh controller.
// With --security DIR (imp_deploy keys: `replay`) it may publish only imp/joint_state,
//             imp/wrench, imp/cartesian_setpoint, imp/mode_command and imp/diagnostics: select
//             them with --allow (another recorded topic's writer is refused, exit 1).
// Exit status 0 when done (and, with --compare, every answer identical to the recording), 1 on
// failure or a difference, 2 on bad arguments.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "imp/error.h"
#include "imp/mcap/reader.h"
#include "imp/regular_file.h"
#include "record/topic_filter.h"
#include "replay/replayer.h"
#include "runtime/cli.h"
#include "runtime/process.h"

namespace {

using namespace imp;

constexpr const char* kDescription =
    "imp_replay: publishes an MCAP recording back onto DDS (docs/recording.md).";
constexpr const char* kFooter =
    "Use --clock to pick the QoS class of the recording (lockstep or wall) and --domain for the\n"
    "target domain.";

double ParseRate(const std::string& v) {
  char* end = nullptr;
  const double r = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !(r > 0)) {
    throw Error("--rate: expected a factor > 0, got '" + v + "'");
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  replay::ReplayOptions options;
  runtime::ProcessSpec spec("imp_replay", "imp_replay", kDescription);
  spec.footer = kFooter;
  spec.realtime_priority = 0;  // a replay is not part of the control loop
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--input", options.recording, "FILE: MCAP recording (imp_record)");
    runtime::AddRepeatable(
        app, "--allow",
        [&](const std::string& v) {
          for (auto& p : record::SplitPatterns(v, "--allow")) options.allow.push_back(p);
        },
        "only topics matching these patterns (comma-separated, '*' wildcard)");
    runtime::AddRepeatable(
        app, "--block",
        [&](const std::string& v) {
          for (auto& p : record::SplitPatterns(v, "--block")) options.block.push_back(p);
        },
        "never topics matching these patterns");
    app.add_option_function<std::string>(
        "--rate", [&](const std::string& v) { options.rate = ParseRate(v); },
        "F: original timing sped up by F (default 1: as recorded)");
    app.add_flag_callback(
        "--fast", [&] { options.pace = replay::Pace::kFast; }, "as fast as possible");
    app.add_flag_callback(
        "--lockstep", [&] { options.pace = replay::Pace::kLockstep; },
        "step by step (grouped by header.seq): after each step's messages, wait for the "
        "JointCommand answering its JointState (replay into a lockstep controller)");
    app.add_flag("--arm", options.arm,
                 "send the run command (ModeCommand kRun to \"*\") once every replayed topic has "
                 "a reader");
    app.add_flag("--compare", options.compare,
                 "compare the JointCommands that come back with the recorded ones (same "
                 "answered_seq); exit status 1 unless all are bit-for-bit identical");
  };
  spec.check = [&](const runtime::ProcessOptions&) {
    if (options.recording.empty()) throw Error("--input FILE is required");
    CheckRegularFile(options.recording, mcap::kMaxFileBytes);  // before any DDS entity exists
  };
  return runtime::RunProcess(argc, argv, spec, [&](runtime::ProcessContext& ctx) -> int {
    const replay::ReplayResult r = replay::Replay(options, *ctx.participant, ctx.qos, *ctx.stop);
    std::printf("published %llu messages", static_cast<unsigned long long>(r.published));
    if (options.pace == replay::Pace::kLockstep) {
      std::printf(", %llu steps answered", static_cast<unsigned long long>(r.steps));
    }
    std::printf("\n");
    if (!options.compare) return 0;
    std::printf(
        "compared %llu JointCommands: %llu identical, %llu never answered, max |dtau| "
        "%.3g Nm\n",
        static_cast<unsigned long long>(r.compared), static_cast<unsigned long long>(r.identical),
        static_cast<unsigned long long>(r.missing), r.max_tau_difference_Nm);
    return r.compared > 0 && r.identical == r.compared && r.missing == 0 ? 0 : 1;
  });
}
