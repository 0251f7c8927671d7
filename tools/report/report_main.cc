// imp_report: renders the paper's figures (Figs. 2–6) and its table of ‖ξ‖L2, ‖ξ̇‖L2 (29–30) and
// J (31) from one or several MCAP recordings of the ControllerState stream. Several runs of one
// law (the paper averaged five) are combined as the paper does.

#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/system_config.h"
#include "imp/cli/app.h"
#include "imp/cli/data_dir.h"
#include "imp/error.h"
#include "record/file_digest.h"
#include "report/recorded_runs.h"
#include "report/report_writer.h"

extern char** environ;

namespace {

using namespace imp;

struct Options {
  std::vector<std::string> recordings;
  std::string out, config = cli::DefaultConfigPath(), profile, python = "/usr/bin/python3";
  bool figures = true;
  bool by_recording = false;  ///< each recording's runs apart from the others' (side by side)
};

// Runs the plotting script on `dir`; throws imp::Error if it fails or a figure is missing.
void RenderFigures(const std::string& python, const std::string& dir,
                   const std::vector<tools::Figure>& figures) {
  const std::string script = cli::DataPath("tools/report/plot_report.py");
  std::vector<std::string> args = {python, script, dir};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
    throw Error("cannot start " + python + " for the figures");
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw Error(script + " failed (is python3-matplotlib installed?)");
  }
  for (const tools::Figure& fig : figures) {
    if (!std::filesystem::is_regular_file(dir + "/" + fig.file)) {
      throw Error(dir + "/" + fig.file + ": figure was not written");
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  auto app = cli::MakeApp(
      "imp_report",
      "Renders the paper's Figs. 2-6 and its table of |xi|L2, |xi'|L2 (29-30) and J (31) from "
      "MCAP recordings of the ControllerState stream, with how each run was made and more "
      "figures (V(t), contact zoom, per-law panels, joint space; latency and deadline misses of "
      "wall runs). Writes DIR/report.md, DIR/report.html, DIR/summary.json, "
      "DIR/runs/<law>_<n>.csv and DIR/fig*.png. "
      "Exit status 2 on bad arguments, 1 on failure.");
  app->add_option("RECORDING", o.recordings,
                  "an MCAP file written by imp_record, or a directory of them");
  app->add_option("--out", o.out,
                  "where the report goes (default: report/ beside the first "
                  "recording)")
      ->type_name("DIR");
  app->add_option("--config", o.config,
                  "the system configuration the runs used, for h, Table 1 limits and the wall")
      ->type_name("FILE")
      ->capture_default_str();
  app->add_option("--profile", o.profile,
                  "plant profile of the runs (default: the "
                  "configuration's)")
      ->type_name("NAME");
  app->add_flag("--no-figures{false}", o.figures, "write the table and the CSV series only");
  app->add_flag("--by-recording", o.by_recording,
                "combine a law's runs per recording, listed as LAW@NAME (NAME: the file's name "
                "without .mcap), to set runs of different set-ups side by side");
  app->add_option("--python", o.python,
                  "Python with matplotlib for the figures (Debian's, where python3-matplotlib "
                  "lives)")
      ->type_name("EXE")
      ->capture_default_str();
  if (const int status = cli::Parse(*app, argc, argv); status >= 0) return status;
  // Checked here, not by CLI11's required(), which would report it before an unknown option.
  if (o.recordings.empty()) return cli::UsageError("imp_report", "no RECORDING given");
  SystemConfig config;
  std::vector<std::string> files;
  try {
    config = LoadSystemConfig(o.config, o.profile);
    files = tools::ExpandRecordings(o.recordings);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imp_report: %s\n", e.what());
    return 2;
  }
  try {
    if (o.out.empty()) {
      o.out = (std::filesystem::path(files.front()).parent_path() / "report").string();
    }
    std::vector<tools::ReportRun> runs;
    for (const std::string& file : files) {
      for (tools::RecordedRun& r : tools::ReadRecordedRuns(file)) {
        tools::ReportRun run{r.source,
                             r.law,
                             tools::ScoreControllerStates(config, std::move(r.states), true),
                             0,
                             o.by_recording ? std::filesystem::path(file).stem().string() : "",
                             std::move(r.provenance),
                             std::move(r.rates_hz),
                             std::move(r.joints),
                             std::move(r.latency_us),
                             std::move(r.deadlines)};
        double J_sum = 0;
        for (const tools::ScoredSample& s : run.scored.series) J_sum += s.J;
        run.J_mean = J_sum / static_cast<double>(run.scored.series.size());
        runs.push_back(std::move(run));
      }
    }
    tools::WriteReport(o.out, config, runs, record::Sha256OfFile(o.config));
    const std::vector<tools::Figure> figures = tools::Figures(runs);
    if (o.figures) RenderFigures(o.python, o.out, figures);
    for (const tools::LawSummary& l : tools::SummariseByLaw(runs)) {
      std::printf("%-6s runs %d  |xi|L2 %.6f m  |xi'|L2 %.6f m/s  mean J %.4g\n", l.key.c_str(),
                  l.runs, l.xi_L2_m, l.xi_dot_L2_m_s, l.J_mean);
    }
    std::printf("report: %s/report.md (and report.html, %s)\n", o.out.c_str(),
                o.figures ? (std::to_string(figures.size()) + " figures").c_str() : "no figures");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imp_report: %s\n", e.what());
    return 1;
  }
  return 0;
}
