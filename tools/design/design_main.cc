// imp_design: the design tool of the paper's title (§3, Theorem 3.1) as a command.
//   imp_design check CONFIG [--law NAME] [--profile NAME] [--json]
// verifies, for the configured potential and gains, the theorem's conditions and what the
// sampled-data loop at h needs (docs/design.md). Exit 0: every condition holds; 2: one fails,
// or a usage or configuration error; 1: a runtime failure.

#include <chrono>
#include <cstdio>
#include <string>

#include "design/design_table.h"
#include "design/system_design_check.h"
#include "imp/cli/app.h"
#include "imp/cli/checks.h"
#include "imp/error.h"
#include "imp/potential_registry.h"

namespace {

struct CheckOptions {
  std::string config;
  std::string law;
  std::string profile;
  bool json = false;
};

int RunCheck(const CheckOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const imp::SystemConfig config = imp::LoadSystemConfig(o.config, o.profile, o.law);
  const std::vector<imp::CheckRow> rows = imp::tools::CheckSystemDesign(config);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (o.json) {
    std::printf("%s\n", imp::DumpJson(imp::tools::CheckJson(o.config, config.controller.law,
                                                            config.h_s, rows, seconds))
                            .c_str());
  } else {
    imp::tools::PrintCheckTable(stdout, config.controller.law, config.h_s, rows);
    std::printf("check time %.3f s\n", seconds);
  }
  return imp::tools::AllPass(rows) ? imp::cli::kExitOk : imp::cli::kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  auto app = imp::cli::MakeApp(
      "imp_design", "The design tool (section 3, Theorem 3.1): checks a potential and its gains.");
  CheckOptions check;
  CLI::App* check_cmd = app->add_subcommand(
      "check",
      "U_p(0) = 0, grad U_p(0) = 0, U_p > 0 and xi^T grad U_p > 0 over the task's ball, (33), "
      "the force filter (8), the sampled-data loop at h and the peak torque against Table 1. "
      "Exit 0 when all hold, 2 when one fails.");
  check_cmd->add_option("CONFIG", check.config, "system configuration")
      ->required()
      ->type_name("FILE");
  check_cmd->add_option("--law", check.law, imp::LawNameList() + " (default: the config's)")
      ->type_name("LAW")
      ->check(imp::cli::ParsedBy([](const std::string& v) { imp::ParseLaw(v); }));
  check_cmd->add_option("--profile", check.profile, "plant profile (default: the config's)")
      ->type_name("NAME");
  check_cmd->add_flag("--json", check.json, "one JSON object instead of the table");
  if (const int status = imp::cli::Parse(*app, argc, argv); status >= 0) return status;
  // Checked here, not by CLI11's require_subcommand, which would name the missing subcommand
  // before an unknown option (as imp_mcap does).
  if (!check_cmd->parsed())
    return imp::cli::UsageError("imp_design", "a command is required: check");
  try {
    return RunCheck(check);
  } catch (const imp::Error& e) {
    std::fprintf(stderr, "imp_design: %s\n", e.what());
    return imp::cli::kExitUsage;
  }
}
