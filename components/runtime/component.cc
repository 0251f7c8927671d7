#include "runtime/component.h"

#include <cstdio>

#include "imp/error.h"
#include "runtime/periodic_clock.h"
#include "wire/convert.h"
#include "wire/inbound.h"

namespace imp::runtime {

using namespace std::chrono_literals;

Component::Component(ProcessContext& ctx, std::vector<PeerRequirement> peers)
    : ctx_(ctx),
      peers_(std::move(peers)),
      diagnostics_(ctx.participant->CreateWriter<msg::Diagnostics>(contract::kDiagnostics,
                                                                   ctx.qos.diagnostics)),
      commands_(ctx.participant->CreateReader<msg::ModeCommand>(
          contract::kModeCommand, ctx.qos.command,
          [this](const msg::ModeCommand& c) { command_box_.Put(c); })) {
  // An observation aid: a file that cannot be written costs the timeline, never the run
  // (imp_run then reports the misses as untimed). Tried now, so that the warning comes early.
  if (!ctx.options.miss_timeline.empty()) {
    try {
      auto misses = std::make_unique<MissTimeline>();
      WriteMissTimeline(*misses, ctx.options.miss_timeline);
      misses_ = std::move(misses);
    } catch (const Error& e) {
      Log(LogLevel::kWarn, ctx_.name, std::string(e.what()) + " (no miss timeline kept)");
    }
  }
}

std::optional<msg::ModeCommand> Component::TakeCommand() {
  std::lock_guard<std::mutex> lock(command_notifier_.mutex());
  if (command_box_.CountLocked() == commands_taken_) return std::nullopt;
  commands_taken_ = command_box_.CountLocked();
  return command_box_.LatestLocked();
}

bool Component::AwaitPeers(std::chrono::seconds timeout) {
  const std::uint64_t deadline =
      MonotonicNs() + static_cast<std::uint64_t>(timeout.count()) * 1000000000ULL;
  while (!ctx_.stop->requested()) {
    bool all = true;
    for (const PeerRequirement& p : peers_) all = all && p.met();
    if (all) {
      SetMode(msg::Mode::kReady, "all peers matched");
      return true;
    }
    if (MonotonicNs() > deadline) {
      for (const PeerRequirement& p : peers_) {
        if (!p.met())
          Log(ctx_.name, "not matched after " + std::to_string(timeout.count()) + " s: " + p.what);
      }
      const std::vector<std::string> stalled = ctx_.participant->Unauthenticated();
      if (!stalled.empty()) {
        std::string names;
        for (const std::string& n : stalled) names += (names.empty() ? "" : ", ") + n;
        Log(ctx_.name, "discovered but not authenticated after " + std::to_string(timeout.count()) +
                           " s: " + names +
                           " (a DDS Security handshake that stalled; docs/deploy.md)");
      }
      return false;
    }
    MaybePublish();
    ctx_.stop->WaitFor(20ms);  // matching is reported by DDS threads; re-check at 50 Hz
  }
  return false;
}

bool Component::AwaitRun() {
  while (!ctx_.stop->requested()) {
    MaybePublish();  // PollCommands takes a kRun addressed to this component: armed_once_
    if (armed_once_) {
      SetMode(msg::Mode::kRunning, "run command received");
      return true;
    }
    // Wakes on a command's arrival; the timeout only bounds how late a stop is noticed.
    command_notifier_.WaitFor([&] { return command_box_.CountLocked() != commands_taken_; }, 20ms);
  }
  return false;
}

void Component::SetMode(msg::Mode mode, const std::string& reason) {
  mode_ = mode;
  reason_ = reason;
  Publish();
}

void Component::SetModeAndLog(msg::Mode mode, const std::string& reason) {
  SetMode(mode, reason);
  Log(ctx_.name, reason);
}

void Component::PollCommands() {
  if (finished_) return;
  while (auto c = TakeCommand()) {
    const wire::ModeRequest request = wire::ClassifyModeCommand(*c, ctx_.name);
    if (request == wire::ModeRequest::kRun) {
      if (armed_once_ && c->header.seq != armed_seq_) rearm_ = true;
      armed_once_ = true;
      armed_seq_ = c->header.seq;
    }
    if (request == wire::ModeRequest::kStop) {
      Publish();  // final counts
      frozen_ = Reported();
      finished_ = true;
      SetMode(msg::Mode::kReady, "task finished");
    }
  }
}

bool Component::TakeRearm() {
  const bool r = rearm_;
  rearm_ = false;
  return r;
}

void Component::StartCounting() {
  if (counting_) return;
  counting_ = true;
  if (poll_) poll_(&dds_baseline_);
  dds_counts_ = dds_baseline_;  // so that Reported() never subtracts a newer baseline
}

void Component::MaybePublish() {
  PollCommands();
  if (MonotonicNs() - last_publish_ns_ >= 500000000ULL) Publish();
}

ComponentCounters Component::Reported() const {
  if (finished_) return frozen_;
  ComponentCounters r = counters_;
  if (counting_) {
    r.deadline_missed += dds_counts_.deadline_missed - dds_baseline_.deadline_missed;
    r.liveliness_lost += dds_counts_.liveliness_lost - dds_baseline_.liveliness_lost;
    r.samples_rejected += dds_counts_.samples_rejected - dds_baseline_.samples_rejected;
  }
  return r;
}

void Component::PollDdsCounts() {
  if (!poll_ || finished_) return;
  dds_counts_ = ComponentCounters{};
  poll_(&dds_counts_);
}

void Component::NoteMissesAt(std::uint64_t now_ns) {
  if (misses_ && counting_ && !finished_) misses_->Note(now_ns, Reported().deadline_missed);
}

void Component::NoteMisses() {
  if (!misses_ || !counting_ || finished_) return;
  if (noted_by_publish_) {  // this cycle's Publish() polled and noted them already
    noted_by_publish_ = false;
    return;
  }
  PollDdsCounts();
  NoteMissesAt(MonotonicNs());
}

void Component::Publish() {
  last_publish_ns_ = MonotonicNs();
  PollDdsCounts();
  NoteMissesAt(last_publish_ns_);
  noted_by_publish_ = misses_ != nullptr;
  msg::Diagnostics d;
  d.header = wire::MakeHeader(seq_++, last_publish_ns_, ctx_.name);
  d.component = ctx_.name;
  d.mode = mode_;
  d.reason = reason_.substr(0, msg::Diagnostics::kReasonMaxLength);
  const ComponentCounters r = Reported();
  d.deadline_missed = r.deadline_missed;
  d.liveliness_lost = r.liveliness_lost;
  d.samples_rejected = r.samples_rejected;
  d.overruns = r.overruns;
  d.torque_rate_limited = r.torque_rate_limited;
  d.conflicting_answers = r.conflicting_answers;
  d.command_writers = command_writers_.substr(0, msg::Diagnostics::kCommandWritersMaxLength);
  const LatencySummary s = latency_.Summary();
  d.latency_p50_us = s.p50_us;
  d.latency_p99_us = s.p99_us;
  d.latency_max_us = s.max_us;
  diagnostics_.Write(d);
}

void Component::LogSummary() const {
  const LatencySummary s = latency_.Summary();
  const ComponentCounters r = Reported();
  char line[512];
  std::snprintf(
      line, sizeof(line),
      "stopped in mode %s: cycles=%llu deadline_missed=%llu liveliness_lost=%llu "
      "rejected=%llu overruns=%llu rate_limited=%llu conflicting=%llu latency_us p50=%.1f "
      "p99=%.1f max=%.1f",
      msg::EnumName(mode_), static_cast<unsigned long long>(r.cycles),
      static_cast<unsigned long long>(r.deadline_missed),
      static_cast<unsigned long long>(r.liveliness_lost),
      static_cast<unsigned long long>(r.samples_rejected),
      static_cast<unsigned long long>(r.overruns),
      static_cast<unsigned long long>(r.torque_rate_limited),
      static_cast<unsigned long long>(r.conflicting_answers), s.p50_us, s.p99_us, s.max_us);
  Log(ctx_.name, line);
  if (misses_) {
    try {
      WriteMissTimeline(*misses_, ctx_.options.miss_timeline);
    } catch (const Error& e) {
      Log(LogLevel::kError, ctx_.name, e.what());
    }
  }
}

}  // namespace imp::runtime
