// imp_design: the design tool of the paper's title (§3, Theorem 3.1) as a command.
//   imp_design check CONFIG [--law NAME] [--profile NAME] [--json]
// verifies, for the configured potential and gains, the theorem's conditions and what the
// sampled-data loop at h needs (docs/design.md). Exit 0: every condition holds; 2: one fails,
// or a usage or configuration error; 1: a runtime failure.
//   imp_design sweep STUDY [--runs N --seed S] [--threads T] [--out DIR] [--progress]
// runs a study's laws × gains (and N Monte Carlo draws each) over the in-process simulation on
// every core and writes DIR/sweep.csv, DIR/sweep.json and DIR/pareto.png. Exit 0 when written;
// 2: a usage or study error; 1: a runtime failure (e.g. the plot).

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "design/design_table.h"
#include "design/progress_bar.h"
#include "design/study_output.h"
#include "design/system_design_check.h"
#include "imp/cli/app.h"
#include "imp/cli/checks.h"
#include "imp/cli/data_dir.h"
#include "imp/error.h"
#include "imp/potential_registry.h"

extern char** environ;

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

struct SweepOptions {
  std::string study;
  int runs = 0;
  unsigned long long seed = 1;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string out = "sweep";
  bool progress = false, plot = true;
  std::string python = "/usr/bin/python3";
};

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw imp::Error(path + ": cannot write");
}

// python3 plot_pareto.py CSV PNG (python3-matplotlib, as imp_report's figures).
bool PlotPareto(const std::string& python, const std::string& csv, const std::string& png) {
  const std::string script = imp::cli::DataPath("tools/design/plot_pareto.py");
  std::vector<std::string> args = {python, script, csv, png};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return false;
  int status = 0;
  return waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

int RunSweep(const SweepOptions& o) {
  const imp::tools::Study study = imp::tools::LoadStudy(o.study);
  std::filesystem::create_directories(o.out);
  imp::tools::ProgressBar bar(stderr);
  const bool show = o.progress || isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  const imp::tools::StudyResult result = imp::tools::RunStudy(
      study, o.runs, o.seed, o.threads,
      show ? imp::tools::ProgressFn([&](size_t d, size_t t) { bar.Update(d, t); }) : nullptr);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const size_t experiments = result.designs.size() * (1 + result.draws.size());
  const std::string csv = o.out + "/sweep.csv";
  WriteFile(csv, imp::tools::StudyCsv(result));
  imp::Json json = imp::tools::StudyJson(result, o.runs, o.seed);
  json["study"] = o.study;
  json["threads"] = o.threads;
  json["experiments"] = experiments;
  json["wall_time_s"] = seconds;
  WriteFile(o.out + "/sweep.json", imp::DumpJson(json, 1) + "\n");
  imp::tools::PrintStudyTable(stdout, result);
  std::printf(
      "%zu experiments in %.2f s on %d threads (%.2f experiments/s); wrote %s, %s/sweep.json\n",
      experiments, seconds, o.threads, experiments / seconds, csv.c_str(), o.out.c_str());
  if (o.plot) {
    const std::string png = o.out + "/pareto.png";
    if (!PlotPareto(o.python, csv, png)) {
      std::fprintf(stderr,
                   "imp_design: the Pareto plot failed (is python3-matplotlib installed?)\n");
      return imp::cli::kExitFailure;
    }
    std::printf("wrote %s\n", png.c_str());
  }
  return imp::cli::kExitOk;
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
  SweepOptions sweep;
  CLI::App* sweep_cmd = app->add_subcommand(
      "sweep",
      "Runs a study's laws x gains over the in-process simulation on every core (and with "
      "--runs N, N Monte Carlo draws of the rig's uncertain quantities per design, paired): "
      "DIR/sweep.csv, DIR/sweep.json, DIR/pareto.png.");
  sweep_cmd->add_option("STUDY", sweep.study, "study file (docs/design.md)")
      ->required()
      ->type_name("FILE");
  sweep_cmd->add_option("--runs", sweep.runs, "Monte Carlo runs per design (0: none)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  sweep_cmd->add_option("--seed", sweep.seed, "seed of the draws")->capture_default_str();
  sweep_cmd->add_option("--threads", sweep.threads, "worker threads (default: every core)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  sweep_cmd->add_option("--out", sweep.out, "output folder")
      ->type_name("DIR")
      ->capture_default_str();
  sweep_cmd->add_flag("--progress", sweep.progress,
                      "progress bar with ETA on stderr also when it is not a terminal");
  sweep_cmd->add_flag("!--no-plot", sweep.plot, "skip the Pareto plot");
  sweep_cmd->add_option("--python", sweep.python, "Python with matplotlib for the plot")
      ->type_name("EXE")
      ->capture_default_str();
  if (const int status = imp::cli::Parse(*app, argc, argv); status >= 0) return status;
  // Checked here, not by CLI11's require_subcommand, which would name the missing subcommand
  // before an unknown option (as imp_mcap does).
  if (!check_cmd->parsed() && !sweep_cmd->parsed())
    return imp::cli::UsageError("imp_design", "a command is required: check or sweep");
  try {
    return check_cmd->parsed() ? RunCheck(check) : RunSweep(sweep);
  } catch (const imp::Error& e) {
    std::fprintf(stderr, "imp_design: %s\n", e.what());
    return imp::cli::kExitUsage;
  }
}
