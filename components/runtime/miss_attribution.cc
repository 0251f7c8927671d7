#include "runtime/miss_attribution.h"

#include <algorithm>
#include <cmath>

#include "imp/error.h"

namespace imp::runtime {

AttributionRule RuleFor(double h_s, double deadline_s, double probe_period_s) {
  if (!(h_s > 0) || !(deadline_s > 0) || !(probe_period_s > 0) || !std::isfinite(h_s) ||
      !std::isfinite(deadline_s) || !std::isfinite(probe_period_s))
    throw Error("RuleFor: the period, deadline and probe period must be finite and > 0");
  const auto ns = [](double s) { return static_cast<std::uint64_t>(std::llround(s * 1e9)); };
  return {ns(0.5 * h_s), ns(deadline_s + 2 * h_s), ns(probe_period_s)};
}

MissAttribution AttributeMisses(const std::vector<MissEvent>& misses, std::vector<HostPause> pauses,
                                const AttributionRule& rule) {
  pauses.erase(std::remove_if(pauses.begin(), pauses.end(),
                              [&](const HostPause& p) { return p.late_ns < rule.min_pause_ns; }),
               pauses.end());
  std::sort(pauses.begin(), pauses.end(),
            [](const HostPause& a, const HostPause& b) { return a.woke_ns < b.woke_ns; });
  std::uint64_t longest = 0;
  for (const HostPause& p : pauses) longest = std::max(longest, p.late_ns);

  MissAttribution a;
  for (const MissEvent& m : misses) {
    a.timed += m.count;
    const std::uint64_t from = m.t_ns > rule.before_ns ? m.t_ns - rule.before_ns : 0;
    const std::uint64_t to = m.t_ns + rule.after_ns;
    // Pauses ending at or after `from`, in order of their end; one that also starts by `to`
    // overlaps. Past an end of to + longest no pause can start by `to`.
    auto p = std::lower_bound(pauses.begin(), pauses.end(), from,
                              [](const HostPause& q, std::uint64_t t) { return q.woke_ns < t; });
    bool explained = false, woke_late = false;
    for (; p != pauses.end() && p->woke_ns <= to + longest && !woke_late; ++p) {
      if (p->woke_ns - p->late_ns <= to) {
        explained = true;
        woke_late = p->late_ns - std::min(p->queued_ns, p->late_ns) >= rule.min_pause_ns;
      }
    }
    if (explained) {
      a.explained += m.count;
      if (!woke_late) a.explained_queued += m.count;
    } else if (a.unexplained_ns.size() < MissAttribution::kListed) {
      a.unexplained_ns.push_back(m.t_ns);
    }
  }
  return a;
}

}  // namespace imp::runtime
