#pragma once
// imp_run --launch FILE: how each process is started when the system is spread over hosts
// (written by deploy/imp_deploy). One line per process, fields separated by TAB:
//
//   NAME <TAB> token <TAB> ... {} ... <TAB> token
//
// `{}` stands for imp_run's own command line of the process (binary, --config, --qos, --clock,
// --vendor, --domain, --law, --profile); tokens before it wrap it (e.g. `/usr/bin/ip netns exec
// imp-robot /usr/bin/env K=V`, `/usr/bin/ssh user@host`), tokens after it are extra options
// (`--interface`, `--peer`, a per-host `--config`, which overrides the earlier one).
// `{prefix=P}` in place of `{}` is the same command line with the binary taken from the prefix
// the project is installed under on that host: P/bin/imp_NAME instead of imp_run's own folder.
// Lines starting with '#' and empty lines are ignored. Header-only: imp_run is one target.

#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "imp/error.h"

namespace imp::tools {

/// The prefix P of a `{prefix=P}` hole, "" for `{}`; std::nullopt for any other token.
inline std::optional<std::string> LaunchHole(const std::string& token) {
  if (token == "{}") return std::string();
  const std::string open = "{prefix=";
  if (token.size() > open.size() + 1 && token.compare(0, open.size(), open) == 0 &&
      token.back() == '}' && token[open.size()] == '/') {
    return token.substr(open.size(), token.size() - open.size() - 1);
  }
  return std::nullopt;
}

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
    for (const std::string& f : fields) holes += LaunchHole(f) ? 1 : 0;
    if (fields.size() < 2 || holes != 1) {
      throw Error(where + "expected NAME, tokens and one {} (or {prefix=/ABSOLUTE/PATH})");
    }
    if (plan.count(fields[0]) != 0) throw Error(where + "process '" + fields[0] + "' twice");
    plan[fields[0]] = std::vector<std::string>(fields.begin() + 1, fields.end());
  }
  return plan;
}

/// The command line of one process: the plan's template with `{}` replaced by `own` (whose
/// first word is the binary), `{prefix=P}` by `own` with the binary P/bin/<its file name>.
inline std::vector<std::string> ExpandLaunch(const std::vector<std::string>& pattern,
                                             const std::vector<std::string>& own) {
  std::vector<std::string> argv;
  for (const std::string& token : pattern) {
    if (const std::optional<std::string> prefix = LaunchHole(token)) {
      const size_t first = argv.size();
      argv.insert(argv.end(), own.begin(), own.end());
      if (!prefix->empty() && first < argv.size()) {
        argv[first] = *prefix + "/bin/" + argv[first].substr(argv[first].find_last_of('/') + 1);
      }
    } else {
      argv.push_back(token);
    }
  }
  return argv;
}

}  // namespace imp::tools
