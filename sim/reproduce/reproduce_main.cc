// imp_reproduce: the paper's experiment (§4) in one process, on simulated time, for any of the
// three laws under a named plant profile. Prints the table of (29)–(30) and peaks beside the
// paper's values, optionally one JSON object per run, and writes the time series as CSV.

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "experiment/experiment.h"
#include "experiment/run_report.h"
#include "imp/error.h"

namespace {

constexpr const char* kUsage = R"(usage: imp_reproduce [options]
  --config FILE    system configuration (default: %s)
  --profile NAME   plant profile: ideal, rig, or a path to a profile .yaml (default: the config's)
  --law LAW        pd, tanhd, hogan or all (default: all)
  --json           also print one JSON object per run
  --csv DIR        write DIR/<law>_<profile>.csv with the time series of every run
  --help           this text
)";

struct Options {
  std::string config = IMP_DEFAULT_CONFIG;
  std::string profile;
  std::string law = "all";
  bool json = false;
  std::string csv_dir;
};

int UsageError(const std::string& message) {
  std::fprintf(stderr, "imp_reproduce: %s\n", message.c_str());
  std::fprintf(stderr, kUsage, IMP_DEFAULT_CONFIG);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* flag) -> const char* {
      if (i + 1 >= argc) return nullptr;
      (void)flag;
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::printf(kUsage, IMP_DEFAULT_CONFIG);
      return 0;
    } else if (a == "--json") {
      o.json = true;
    } else if (a == "--config" || a == "--profile" || a == "--law" || a == "--csv") {
      const char* v = value(a.c_str());
      if (v == nullptr) return UsageError("option " + a + " needs a value");
      (a == "--config"    ? o.config
       : a == "--profile" ? o.profile
       : a == "--law"     ? o.law
                          : o.csv_dir) = v;
    } else {
      return UsageError("unknown argument '" + a + "'");
    }
  }

  try {
    std::vector<imp::Law> laws;
    if (o.law == "all") {
      laws = {imp::Law::kPd, imp::Law::kTanhD, imp::Law::kHogan};
    } else {
      try {
        laws = {imp::ParseLaw(o.law)};
      } catch (const imp::Error& e) {
        throw imp::Error(std::string("--law: ") + e.what());
      }
    }
    // Every law that will run is checked against the gains (eq. 33) before the first run.
    std::vector<imp::SystemConfig> configs;
    for (imp::Law law : laws)
      configs.push_back(imp::LoadSystemConfig(o.config, o.profile, imp::LawName(law)));
    std::vector<imp::RunSummary> runs;
    for (size_t i = 0; i < laws.size(); ++i) {
      const imp::Law law = laws[i];
      const imp::SystemConfig& config = configs[i];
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
