#pragma once
// imp_run --launch FILE: how each process is started when the system is spread over hosts
// (written by deploy/imp_deploy). One line per process, fields separated by TAB:
//
//   NAME <TAB> token <TAB> ... {} ... <TAB> token
//
// `{}` stands for imp_run's own command line of the process (binary, --config, --qos, --clock,
// --vendor, --domain, --law, --profile); tokens before it wrap it (e.g. `/usr/bin/ip netns exec
// imp-robot /usr/bin/env K=V`, `/usr/bin/ssh user@host`), tokens after it are extra options
// (`--interface`, `--peer`, a per-host `--config`, which overrides the earlier one). Lines
// starting with '#' and empty lines are ignored. Header-only: imp_run is one target.

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "imp/error.h"

namespace imp::tools {

using LaunchPlan = std::map<std::string, std::vector<std::string>>;

/// Reads a launch plan; throws imp::Error naming the file and line on a malformed line.
inline LaunchPlan LoadLaunchPlan(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read launch plan");
  LaunchPlan plan;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    size_t start = 0;
    while (true) {
      const size_t tab = line.find('\t', start);
      fields.push_back(line.substr(start, tab - start));
      if (tab == std::string::npos) break;
      start = tab + 1;
    }
    const std::string where = path + ":" + std::to_string(number) + ": ";
    int holes = 0;
    for (const std::string& f : fields) holes += f == "{}" ? 1 : 0;
    if (fields.size() < 2 || holes != 1) throw Error(where + "expected NAME, tokens and one {}");
    if (plan.count(fields[0]) != 0) throw Error(where + "process '" + fields[0] + "' twice");
    plan[fields[0]] = std::vector<std::string>(fields.begin() + 1, fields.end());
  }
  return plan;
}

/// The command line of one process: the plan's template with `{}` replaced by `own`.
inline std::vector<std::string> ExpandLaunch(const std::vector<std::string>& pattern,
                                             const std::vector<std::string>& own) {
  std::vector<std::string> argv;
  for (const std::string& token : pattern) {
    if (token == "{}") {
      argv.insert(argv.end(), own.begin(), own.end());
    } else {
      argv.push_back(token);
    }
  }
  return argv;
}

}  // namespace imp::tools
