#include "imp/contract/qos_profile.h"

#include <chrono>
#include <cmath>
#include <string>

#include "imp/error.h"

namespace imp::contract {
namespace {

constexpr double kMaxDuration_s = 86400.0;  ///< Longest deadline or lease (fits in ns).
constexpr int kMaxHistory = 10000;          ///< Deepest keep-last history.

std::chrono::nanoseconds Nanoseconds(double s) {
  return std::chrono::nanoseconds(static_cast<long long>(std::llround(s * 1e9)));
}

// Reads one stream class: {reliable, history, transient_local, deadline_*, lease_*, liveliness}.
TopicQos LoadTopicQos(const ConfigNode& n, double h_s) {
  n.AllowOnly({"reliable", "history", "transient_local", "deadline_periods", "deadline_s",
               "lease_periods", "lease_s", "liveliness"});
  TopicQos q;
  q.reliable = n.GetBool("reliable", false);
  q.history_depth = n.GetInt("history", 1);
  if (q.history_depth < 0 || q.history_depth > kMaxHistory) {
    n["history"].Fail("must be in [0, 10000] (0: keep all)");
  }
  q.transient_local = n.GetBool("transient_local", false);
  auto duration = [&](const char* periods_key, const char* seconds_key) {
    std::optional<std::chrono::nanoseconds> d;
    if (n.Has(periods_key) && n.Has(seconds_key)) {
      n[seconds_key].Fail(std::string("give either ") + periods_key + " or " + seconds_key);
    }
    if (n.Has(periods_key)) {
      const double p = n[periods_key].AsDouble();
      if (!(p > 0 && p * h_s <= kMaxDuration_s)) {
        n[periods_key].Fail("must be positive and at most one day (86400 s)");
      }
      d = Nanoseconds(p * h_s);
    } else if (n.Has(seconds_key)) {
      const double s = n[seconds_key].AsDouble();
      if (!(s > 0 && s <= kMaxDuration_s)) n[seconds_key].Fail("must be in (0, 86400] s");
      d = Nanoseconds(s);
    }
    return d;
  };
  q.deadline = duration("deadline_periods", "deadline_s");
  q.liveliness_lease = duration("lease_periods", "lease_s");
  const std::string kind = n.GetString("liveliness", "automatic");
  if (kind == "manual_by_topic") {
    q.liveliness_kind = LivelinessKind::kManualByTopic;
  } else if (kind != "automatic") {
    n["liveliness"].Fail("'" + kind + "': expected automatic or manual_by_topic");
  }
  return q;
}

}  // namespace

ClockMode ParseClockMode(const std::string& name) {
  if (name == "wall") return ClockMode::kWall;
  if (name == "lockstep") return ClockMode::kLockstep;
  throw Error("unknown clock '" + name + "' (expected wall or lockstep)");
}

const char* ClockModeName(ClockMode mode) { return mode == ClockMode::kWall ? "wall" : "lockstep"; }

QosProfile LoadQosProfile(const std::string& path, ClockMode mode, double h_s) {
  const ConfigNode root = ConfigNode::LoadFile(path);
  root.AllowOnly({"wall", "lockstep"});
  // Both sections are checked whichever clock runs: an error in the file is an error.
  QosProfile chosen;
  for (ClockMode m : {ClockMode::kWall, ClockMode::kLockstep}) {
    const ConfigNode section = root[ClockModeName(m)];
    section.AllowOnly({"periodic", "periodic_ahead", "state", "diagnostics", "command"});
    QosProfile p;
    p.periodic = LoadTopicQos(section["periodic"], h_s);
    // Lockstep: sample k + kStepsAhead is written once the controller has received sample
    // k - 1, so k and the ones after it may all be unacknowledged then; a shallower keep-last
    // history could drop k before it is delivered, and the run would stop at step k.
    const bool lockstep = m == ClockMode::kLockstep;
    const auto too_shallow = [&](int depth) {
      return lockstep && depth != 0 && depth < kStepsAhead + 1;
    };
    if (section.Has("periodic_ahead")) {  // a class of its own
      p.periodic_ahead = LoadTopicQos(section["periodic_ahead"], h_s);
      if (too_shallow(p.periodic_ahead.history_depth)) {
        const ConfigNode n = section["periodic_ahead"];
        (n.Has("history") ? n["history"] : n)
            .Fail("must be 0 (keep all) or at least " + std::to_string(kStepsAhead + 1) +
                  ": the stream is written " + std::to_string(kStepsAhead) + " step(s) ahead");
      }
    } else {  // periodic's, deep enough (an override of periodic reaches the setpoints too)
      p.periodic_ahead = p.periodic;
      if (too_shallow(p.periodic_ahead.history_depth))
        p.periodic_ahead.history_depth = kStepsAhead + 1;
    }
    p.state = LoadTopicQos(section["state"], h_s);
    p.diagnostics = LoadTopicQos(section["diagnostics"], h_s);
    p.command = LoadTopicQos(section["command"], h_s);
    if (m == mode) chosen = p;
  }
  return chosen;
}

}  // namespace imp::contract
