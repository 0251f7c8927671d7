#pragma once
// What every process does besides its cycle: announce readiness once its DDS endpoints have
// matched their peers, publish Diagnostics twice a second, wait for the run command, and print a
// summary when it stops.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "imp/contract/topics.h"
#include "imp/transport/transport.h"
#include "runtime/latency_stats.h"
#include "runtime/mailbox.h"
#include "runtime/miss_timeline.h"
#include "runtime/process.h"

namespace imp::runtime {

/// A named condition on DDS matching that must hold before the component is ready.
struct PeerRequirement {
  std::string what;  ///< e.g. "JointCommand reader (joint_io)"
  std::function<bool()> met;
};

/// A writer's requirement: `readers` of the system's readers matched (`what` names them), and
/// beyond them one per observer of --observers (a recorder), whose readers a writer must have
/// matched before the run's first sample or that sample never reaches them. `writer` must outlive
/// the requirement.
template <class T>
PeerRequirement ReadersMatched(const ProcessContext& ctx, const std::string& what,
                               const transport::Writer<T>& writer, int readers) {
  const int observers = ctx.options.observers;
  return {observers > 0 ? what + " and " + std::to_string(observers) + " observer(s)" : what,
          [&writer, wanted = readers + observers] { return writer.MatchedReaders() >= wanted; }};
}

/// Counters a component reports; the cycle thread updates them, Publish() reads them.
struct ComponentCounters {
  std::uint64_t cycles = 0;
  std::uint64_t deadline_missed = 0;  ///< DDS deadline events plus own per-cycle checks.
  std::uint64_t liveliness_lost = 0;
  std::uint64_t samples_rejected = 0;
  std::uint64_t overruns = 0;
  std::uint64_t torque_rate_limited = 0;  ///< joint_io: torques cut by the rate limit.
  std::uint64_t conflicting_answers = 0;  ///< joint_io: JointStates answered twice, differently.
};

class Component {
 public:
  Component(ProcessContext& ctx, std::vector<PeerRequirement> peers);

  /// Waits until every requirement holds (publishing Diagnostics meanwhile). False if stopped
  /// or timed out (then the unmet requirements are logged).
  bool AwaitPeers(std::chrono::seconds timeout);
  /// Waits for ModeCommand kRun addressed to this component or "*". False if stopped.
  bool AwaitRun();
  /// Publishes Diagnostics if half a second has passed since the last one, and handles a
  /// ModeCommand kStop (the task is over: counters freeze, mode becomes ready again).
  void MaybePublish();
  /// Starts counting DDS events (call on the first cycle): deadline timers also fire while a
  /// component waits for its peers or for the run command, which is not a fault.
  void StartCounting();
  /// True once per kRun command received after the one that started the component: an explicit
  /// re-arm request.
  bool TakeRearm();
  /// True once a kStop command has frozen the counters.
  bool finished() const { return finished_; }
  /// The mode last set (published in Diagnostics).
  msg::Mode mode() const { return mode_; }
  void Publish();
  void SetMode(msg::Mode mode, const std::string& reason);
  /// SetMode, and the reason in the process log (a safe stop, a re-arm).
  void SetModeAndLog(msg::Mode mode, const std::string& reason);

  ComponentCounters& counters() { return counters_; }
  /// joint_io: the JointCommand writers' GUIDs when there is more than one (Diagnostics).
  void SetCommandWriters(const std::string& writers) { command_writers_ = writers; }
  LatencyStats& latency() { return latency_; }
  /// Adds DDS status counts gathered by `poll` (called on every Publish()).
  void SetStatusPoll(std::function<void(ComponentCounters*)> poll) { poll_ = std::move(poll); }
  /// With --miss-timeline: notes the misses counted since the last call, at this instant
  /// (CycleDriver calls it every cycle). Same thread rules as Publish().
  void NoteMisses();
  /// Logs the final summary line (and writes the miss timeline, if kept).
  void LogSummary() const;

 private:
  ProcessContext& ctx_;
  std::vector<PeerRequirement> peers_;
  transport::Writer<msg::Diagnostics> diagnostics_;
  // Mode commands are pushed by the middleware so that AwaitRun wakes on arrival: in wall mode
  // every process starts its loop within a scheduling latency of the others, and the streams'
  // first deadlines do not see a start-up gap.
  Notifier command_notifier_;
  Mailbox<msg::ModeCommand> command_box_{&command_notifier_};
  std::uint64_t commands_taken_ = 0;
  transport::Reader<msg::ModeCommand> commands_;
  msg::Mode mode_ = msg::Mode::kStarting;
  std::string reason_ = "starting";
  std::string command_writers_;
  void PollCommands();
  /// The DDS status counts into dds_counts_ (poll_), unless the counters are frozen.
  void PollDdsCounts();
  /// With --miss-timeline: the misses counted so far, noted at `now_ns`.
  void NoteMissesAt(std::uint64_t now_ns);
  std::optional<msg::ModeCommand> TakeCommand();
  ComponentCounters Reported() const;

  ComponentCounters counters_;
  ComponentCounters dds_counts_, dds_baseline_, frozen_;
  bool counting_ = false, finished_ = false, rearm_ = false;
  bool armed_once_ = false;
  bool noted_by_publish_ = false;  // NoteMisses() need not poll again
  std::uint64_t armed_seq_ = 0;
  std::function<void(ComponentCounters*)> poll_;
  LatencyStats latency_{1 << 20};
  std::uint64_t seq_ = 0;
  std::uint64_t last_publish_ns_ = 0;
  std::unique_ptr<MissTimeline> misses_;  // with --miss-timeline only
};

}  // namespace imp::runtime
