#include "replay/replayer.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "imp/contract/messages.h"
#include "imp/contract/qos_profile.h"
#include "imp/contract/topic_table.h"
#include "imp/contract/topics.h"
#include "imp/error.h"
#include "imp/mcap/reader.h"
#include "imp/transport/cdr.h"
#include "imp/transport/recorded_cdr.h"
#include "record/topic_filter.h"

namespace imp::replay {
namespace {

namespace tp = imp::transport;
using Clock = std::chrono::steady_clock;

/// A writer of one replayed topic that takes recorded CDR payloads (of the recording's schema
/// version: a recording made before the IDL enums is replayed as today's messages).
class CdrWriter {
 public:
  virtual ~CdrWriter() = default;
  /// Decodes and publishes one payload; throws TransportError if it does not decode.
  virtual void Write(const std::vector<std::uint8_t>& cdr) = 0;
  /// header.seq of a payload (lockstep steps are grouped by it).
  virtual std::uint64_t Seq(const std::vector<std::uint8_t>& cdr) const = 0;
  virtual bool Matched() const = 0;
};

template <class T>
class TypedCdrWriter final : public CdrWriter {
 public:
  TypedCdrWriter(tp::Participant& p, const std::string& topic, const contract::TopicQos& qos,
                 int schema_version)
      : writer_(p.CreateWriter<T>(topic, qos)), schema_version_(schema_version) {}
  void Write(const std::vector<std::uint8_t>& cdr) override { writer_.Write(Decode(cdr)); }
  std::uint64_t Seq(const std::vector<std::uint8_t>& cdr) const override {
    return Decode(cdr).header.seq;
  }
  bool Matched() const override { return writer_.MatchedReaders() >= 1; }

 private:
  T Decode(const std::vector<std::uint8_t>& cdr) const {
    return tp::DeserializeRecordedCdr<T>(cdr.data(), cdr.size(), schema_version_);
  }

  tp::Writer<T> writer_;
  int schema_version_;
};

/// One recorded message to publish.
struct Item {
  std::uint64_t log_time_ns = 0;
  std::uint64_t seq = 0;  ///< header.seq
  CdrWriter* writer = nullptr;
  bool joint_state = false;
  std::vector<std::uint8_t> data;
};

/// The JointCommands a fresh controller sends back, by answered_seq.
class Answers {
 public:
  void Put(const msg::JointCommand& c) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      by_seq_[c.answered_seq] = c.tau_Nm;
    }
    changed_.notify_all();
  }
  bool WaitFor(std::uint64_t seq, std::chrono::nanoseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return by_seq_.count(seq) > 0; });
  }
  std::map<std::uint64_t, std::array<double, 2>> Snapshot() {
    std::lock_guard<std::mutex> lock(mutex_);
    return by_seq_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::uint64_t, std::array<double, 2>> by_seq_;
};

std::string At(const ReplayOptions& o, const std::string& topic) {
  return o.recording + ": " + topic + ": ";
}

void Compare(const std::map<std::uint64_t, std::array<double, 2>>& recorded,
             const std::map<std::uint64_t, std::array<double, 2>>& answered, ReplayResult* r) {
  for (const auto& [seq, tau] : recorded) {
    const auto a = answered.find(seq);
    if (a == answered.end()) {
      ++r->missing;
      continue;
    }
    ++r->compared;
    if (std::memcmp(tau.data(), a->second.data(), sizeof(tau)) == 0) ++r->identical;
    for (int j = 0; j < 2; ++j) {
      r->max_tau_difference_Nm =
          std::max(r->max_tau_difference_Nm, std::abs(tau[j] - a->second[j]));
    }
  }
}

}  // namespace

ReplayResult Replay(const ReplayOptions& o, tp::Participant& participant,
                    const contract::QosProfile& qos, runtime::StopSignal& stop) {
  if (!(o.rate > 0)) throw Error("--rate: expected a factor > 0");
  mcap::Reader reader(o.recording);
  const int schema_version = mcap::RecordingSchemaVersion(reader.metadata());
  const std::vector<contract::TopicInfo> selected = record::SelectTopics(o.allow, o.block);

  // One writer per selected topic that the recording has; channel id → writer.
  std::map<std::string, std::unique_ptr<CdrWriter>> writers;
  std::map<std::uint16_t, CdrWriter*> by_channel;
  std::uint16_t command_channel = 0;
  bool has_command_channel = false;
  for (const auto& [id, channel] : reader.channels()) {
    if (channel.topic == contract::kJointCommand) {
      command_channel = id;
      has_command_channel = true;
    }
    const auto info =
        std::find_if(selected.begin(), selected.end(),
                     [&](const contract::TopicInfo& t) { return channel.topic == t.name; });
    if (info == selected.end()) continue;
    if (channel.schema_name != msg::TypeName(info->type)) {
      throw Error(At(o, channel.topic) + "recorded type " + channel.schema_name + ", expected " +
                  std::string(msg::TypeName(info->type)));
    }
    auto& w = writers[channel.topic];
    if (!w) {
      w = msg::VisitMessageType(info->type, [&](auto tag) -> std::unique_ptr<CdrWriter> {
        using T = typename decltype(tag)::type;
        return std::make_unique<TypedCdrWriter<T>>(
            participant, channel.topic, contract::QosOf(qos, info->qos_class), schema_version);
      });
    }
    by_channel[id] = w.get();
  }
  if (writers.empty()) throw Error(o.recording + ": no recorded topic is selected for replay");
  if ((o.compare || o.pace == Pace::kLockstep) && writers.count(contract::kJointCommand)) {
    throw Error("cannot wait for or compare imp/joint_command while replaying it (--block it)");
  }
  if (o.compare && !has_command_channel) {
    throw Error(o.recording + ": --compare needs a recorded imp/joint_command channel");
  }

  // Read everything first: a payload that does not decode is found before anything is sent.
  std::vector<Item> items;
  std::map<std::uint64_t, std::array<double, 2>> recorded_commands;
  mcap::Message m;
  while (reader.Next(&m)) {
    const std::string& topic = reader.channels().at(m.channel_id).topic;
    try {
      if (has_command_channel && m.channel_id == command_channel && o.compare) {
        const auto c = tp::DeserializeRecordedCdr<msg::JointCommand>(m.data.data(), m.data.size(),
                                                                     schema_version);
        recorded_commands[c.answered_seq] = c.tau_Nm;
      }
      const auto w = by_channel.find(m.channel_id);
      if (w == by_channel.end()) continue;
      Item item{m.log_time_ns, w->second->Seq(m.data), w->second, topic == contract::kJointState,
                std::move(m.data)};
      items.push_back(std::move(item));
    } catch (const tp::TransportError& e) {
      throw Error(At(o, topic) + "message at log time " + std::to_string(m.log_time_ns) +
                  " ns does not decode: " + e.what());
    }
  }
  if (o.pace == Pace::kLockstep) {
    std::stable_sort(items.begin(), items.end(),
                     [](const Item& a, const Item& b) { return a.seq < b.seq; });
  }

  // Observers: the controller's answers (lockstep, compare) and its state stream (a lockstep
  // controller waits until someone reads its ControllerState).
  Answers answers;
  std::optional<tp::Reader<msg::JointCommand>> command_reader;
  std::optional<tp::Reader<msg::ControllerState>> state_reader;
  if (o.compare || o.pace == Pace::kLockstep) {
    command_reader.emplace(participant.CreateReader<msg::JointCommand>(
        contract::kJointCommand, qos.periodic,
        [&](const msg::JointCommand& c) { answers.Put(c); }));
    if (!writers.count(contract::kControllerState)) {
      state_reader.emplace(
          participant.CreateReader<msg::ControllerState>(contract::kControllerState, qos.state));
    }
  }
  const auto deadline = Clock::now() + std::chrono::duration<double>(o.match_timeout_s);
  for (const auto& [topic, w] : writers) {
    while (!w->Matched()) {
      if (stop.requested()) return {};
      if (Clock::now() > deadline) throw Error(topic + ": no reader matched (is anyone there?)");
      stop.WaitFor(std::chrono::milliseconds(10));  // poll: matching has no event here
    }
  }
  std::optional<tp::Writer<msg::ModeCommand>> mode_writer;
  if (o.arm) {
    mode_writer.emplace(
        participant.CreateWriter<msg::ModeCommand>(contract::kModeCommand, qos.command));
    msg::ModeCommand run;
    run.header.source = "replay";
    run.header.seq = 1;
    run.target = "*";
    run.command = msg::Command::kRun;
    mode_writer->Write(run);
  }

  ReplayResult result;
  const Clock::time_point start = Clock::now();
  // The earliest log time: file order is arrival order, and a schema-2 recording logs a sample
  // that came before any stamp (a ModeCommand) at 0, which is not paced.
  std::uint64_t t0 = 0;
  for (const Item& item : items) {
    if (item.log_time_ns > 0 && (t0 == 0 || item.log_time_ns < t0)) t0 = item.log_time_ns;
  }
  const auto answer_timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(o.answer_timeout_s));
  bool step_has_joint_state = false;
  std::optional<std::uint64_t> last_joint_state;
  for (std::size_t i = 0; i < items.size() && !stop.requested(); ++i) {
    const Item& item = items[i];
    if (o.pace == Pace::kOriginal && item.log_time_ns > t0) {
      const auto due = start + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                   static_cast<double>(item.log_time_ns - t0) / o.rate));
      const auto now = Clock::now();
      if (due > now) stop.WaitFor(due - now);  // pacing, not synchronisation
    }
    item.writer->Write(item.data);
    ++result.published;
    step_has_joint_state = step_has_joint_state || item.joint_state;
    if (item.joint_state) last_joint_state = item.seq;
    // Lockstep: once the last message of a step with a JointState is out, wait for the answer.
    const bool step_ends = i + 1 == items.size() || items[i + 1].seq != item.seq;
    if (o.pace != Pace::kLockstep || !step_ends) continue;
    const bool wait = step_has_joint_state;
    step_has_joint_state = false;
    if (!wait) continue;
    if (!answers.WaitFor(item.seq, answer_timeout)) {
      if (stop.requested()) break;
      throw Error("step " + std::to_string(item.seq) + ": no JointCommand answered it within " +
                  std::to_string(o.answer_timeout_s) + " s");
    }
    ++result.steps;
  }
  // Free-running replay: give the controller time to answer the last JointState.
  if (o.compare && o.pace != Pace::kLockstep && last_joint_state && !stop.requested()) {
    answers.WaitFor(*last_joint_state, answer_timeout);
  }
  if (o.compare) Compare(recorded_commands, answers.Snapshot(), &result);
  return result;
}

}  // namespace imp::replay
