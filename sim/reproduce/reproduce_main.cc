// imp_reproduce: the paper's experiment (§4) in one process, on simulated time, for any of the
// three laws under a named plant profile. Prints the table of (29)–(30) and peaks beside the
// paper's values, optionally one JSON object per run, and writes the time series as CSV.

#include <cstdio>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/run_report.h"
#include "imp/cli/app.h"
#include "imp/cli/checks.h"
#include "imp/cli/data_dir.h"
#include "imp/error.h"
#include "imp/potential_registry.h"

namespace {

struct Options {
  std::string config = imp::cli::DefaultConfigPath();
  std::string profile;
  std::string law = "all";
  bool json = false;
  std::string csv_dir;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  auto app = imp::cli::MakeApp(
      "imp_reproduce",
      "The paper's experiment (section 4) in one process, on simulated time: the table of "
      "(29)-(30) and peaks beside the paper's values.");
  app->add_option("--config", o.config, "system configuration")
      ->type_name("FILE")
      ->capture_default_str();
  app->add_option("--profile", o.profile,
                  "plant profile: ideal, rig, or a path to a profile .yaml (default: the "
                  "config's)")
      ->type_name("NAME");
  app->add_option("--law", o.law, imp::LawNameList() + ", or all (the paper's three)")
      ->type_name("LAW")
      ->capture_default_str()
      ->check(imp::cli::ParsedBy([](const std::string& v) {
        if (v != "all") imp::ParseLaw(v);
      }));
  app->add_flag("--json", o.json, "also print one JSON object per run");
  app->add_option("--csv", o.csv_dir,
                  "write DIR/<law>_<profile>.csv with the time series of every run")
      ->type_name("DIR");
  if (const int status = imp::cli::Parse(*app, argc, argv); status >= 0) return status;

  try {
    const std::vector<std::string> laws =
        o.law == "all" ? imp::PaperLawNames() : std::vector<std::string>{o.law};
    // Every law that will run is checked against the gains (eq. 33) before the first run; the
    // configuration's parameters of a law stay when it is the one named.
    std::vector<imp::SystemConfig> configs;
    for (const std::string& law : laws)
      configs.push_back(imp::LoadSystemConfig(o.config, o.profile, law));
    std::vector<imp::RunSummary> runs;
    for (const imp::SystemConfig& config : configs) {
      const imp::Law& law = config.controller.law;
      std::vector<imp::CycleRecord> series;
      const imp::RunMetrics m =
          imp::RunExperiment(config, law, [&](const imp::CycleRecord& r) { series.push_back(r); });
      runs.push_back({law, config.profile.name, m});
      if (!o.csv_dir.empty()) {
        const std::string file =
            o.csv_dir + "/" + imp::LawName(law) + "_" + config.profile.name + ".csv";
        imp::WriteSeriesCsv(file, series, m);
        std::fprintf(stderr, "wrote %s\n", file.c_str());
      }
    }
    imp::PrintTable(stdout, runs);
    if (o.json) {
      for (const imp::RunSummary& r : runs) std::printf("%s\n", imp::ToJson(r).c_str());
    }
  } catch (const imp::Error& e) {
    std::fprintf(stderr, "imp_reproduce: %s\n", e.what());
    return 2;
  }
  return 0;
}
