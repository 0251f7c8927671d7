// imp_replay: publishes an MCAP recording back onto DDS (docs/recording.md).
//
// Publishes   every recorded topic of the --allow/--block selection, with its qos.yaml class;
//             with --arm also imp/mode_command (ModeCommand kRun to "*").
// Subscribes  with --lockstep or --compare: imp/joint_command (JointCommand) and
//             imp/controller_state (ControllerState), to pace on and judge a fresh controller.
// Exit status 0 when done (and, with --compare, every answer identical to the recording), 1 on
// failure or a difference, 2 on bad arguments.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "imp/error.h"
#include "record/topic_filter.h"
#include "replay/replayer.h"
#include "runtime/process.h"

namespace {

using namespace imp;

constexpr const char* kUsage = R"(usage: imp_replay --input FILE [options]
  --input FILE          MCAP recording (imp_record)
  --allow LIST          only topics matching these patterns (comma-separated, '*' wildcard)
  --block LIST          never topics matching these patterns
  --rate F              original timing sped up by F (default 1: as recorded)
  --fast                as fast as possible
  --lockstep            step by step (grouped by header.seq): after each step's messages, wait
                        for the JointCommand answering its JointState (replay into a lockstep
                        controller)
  --arm                 send the run command (ModeCommand kRun to "*") once every replayed
                        topic has a reader
  --compare             compare the JointCommands that come back with the recorded ones (same
                        answered_seq); exit status 1 unless all are bit-for-bit identical
Use --clock to pick the QoS class of the recording (lockstep or wall) and --domain for the
target domain.)";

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
  runtime::ExtraOptions extra;
  extra.realtime_priority = 0;  // a replay is not part of the control loop
  extra.flags = {"--fast", "--lockstep", "--arm", "--compare"};
  extra.handle = [&](const std::string& a, const std::string& v) {
    if (a == "--input") {
      options.recording = v;
    } else if (a == "--allow") {
      for (auto& p : record::SplitPatterns(v, a)) options.allow.push_back(p);
    } else if (a == "--block") {
      for (auto& p : record::SplitPatterns(v, a)) options.block.push_back(p);
    } else if (a == "--rate") {
      options.rate = ParseRate(v);
    } else if (a == "--fast") {
      options.pace = replay::Pace::kFast;
    } else if (a == "--lockstep") {
      options.pace = replay::Pace::kLockstep;
    } else if (a == "--arm") {
      options.arm = true;
    } else if (a == "--compare") {
      options.compare = true;
    } else {
      return false;
    }
    return true;
  };
  return runtime::RunProcess(
      argc, argv, "imp_replay", kUsage,
      [&](runtime::ProcessContext& ctx) -> int {
        if (options.recording.empty()) {
          runtime::Log(ctx.name, "--input FILE is required (run with --help for usage)");
          return 2;
        }
        const replay::ReplayResult r =
            replay::Replay(options, *ctx.participant, ctx.qos, *ctx.stop);
        std::printf("published %llu messages", static_cast<unsigned long long>(r.published));
        if (options.pace == replay::Pace::kLockstep) {
          std::printf(", %llu steps answered", static_cast<unsigned long long>(r.steps));
        }
        std::printf("\n");
        if (!options.compare) return 0;
        std::printf(
            "compared %llu JointCommands: %llu identical, %llu never answered, max |dtau| "
            "%.3g Nm\n",
            static_cast<unsigned long long>(r.compared),
            static_cast<unsigned long long>(r.identical),
            static_cast<unsigned long long>(r.missing), r.max_tau_difference_Nm);
        return r.compared > 0 && r.identical == r.compared && r.missing == 0 ? 0 : 1;
      },
      extra);
}
