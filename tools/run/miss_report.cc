#include "run/miss_report.h"

#include <algorithm>

#include "imp/error.h"

namespace imp::tools {

std::string MissTimelinePath(const std::string& log_prefix, const std::string& name) {
  return log_prefix + name + ".misses";
}

MissReport AttributeRunMisses(const std::string& log_prefix,
                              const std::map<std::string, msg::Diagnostics>& diagnostics,
                              const std::vector<runtime::HostPause>& pauses,
                              const runtime::AttributionRule& rule, std::uint64_t run_start_ns) {
  MissReport report;
  report.run_start_ns = run_start_ns;
  std::vector<runtime::MissEvent> all;
  for (const auto& [name, d] : diagnostics) {
    std::uint64_t timed = 0;
    try {
      const runtime::MissFile f = runtime::ReadMissTimeline(MissTimelinePath(log_prefix, name));
      for (const runtime::MissEvent& e : f.events) timed += e.count;
      all.insert(all.end(), f.events.begin(), f.events.end());
    } catch (const Error& e) {
      report.missing.push_back(name + ": " + e.what());
    }
    report.untimed += d.deadline_missed > timed ? d.deadline_missed - timed : 0;
  }
  std::sort(all.begin(), all.end(), [](const runtime::MissEvent& a, const runtime::MissEvent& b) {
    return a.t_ns < b.t_ns;
  });
  report.attribution = runtime::AttributeMisses(all, pauses, rule);
  return report;
}

}  // namespace imp::tools
