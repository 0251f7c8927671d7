#pragma once
// The recorder behind imp_record: one DDS reader per selected topic, each sample serialised to
// CDR in the middleware's callback and queued; the owner's thread writes the queue to MCAP
// (Pump), counts lost samples from header.seq and finally writes the counts into the file.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "imp/contract/messages.h"
#include "imp/contract/qos_profile.h"
#include "imp/contract/topic_table.h"
#include "imp/mcap/writer.h"
#include "imp/transport/transport.h"
#include "record/loss_counter.h"

namespace imp::record {

/// What to record and how.
struct RecorderOptions {
  std::string output;                          ///< MCAP path (numbered when splitting)
  mcap::WriterOptions writer;                  ///< compression, chunk size, splitting
  std::vector<contract::TopicInfo> topics;     ///< from SelectTopics
  bool best_effort = false;                    ///< best-effort readers even for reliable writers
  std::uint64_t max_queue_bytes = 256u << 20;  ///< beyond this, samples are dropped and counted
  std::map<std::string, std::string> info;     ///< written as the "recording" metadata record
  bool lockstep = false;                       ///< the run's clock is simulated time (see RunClock)
  /// How many of the system's processes reach this participant through imp_bridge: the
  /// bridge's one writer per topic stands for all of them (ready sooner, see AllMatched).
  int bridged_processes = 0;
};

/// The reader QoS the recorder uses for a topic whose writers use `writer_qos`: same
/// reliability (unless best_effort) and durability, deep keep-last history, no deadline or
/// liveliness lease requested (always compatible, never a QoS event).
contract::TopicQos RecorderQos(const contract::TopicQos& writer_qos, bool best_effort);

/// "reliable,keep_last=1,transient_local,deadline=0.005s,lease=0.025s" and the like.
std::string DescribeQos(const contract::TopicQos& qos);

/// The MCAP log time of each recorded sample (schema version 2): its header stamp, the run's
/// time [ns] (simulated in lockstep, CLOCK_MONOTONIC in wall mode). Samples without a stamp on
/// that clock (ModeCommand and ActuatorCommand carry 0; Diagnostics and ModeCommand are stamped
/// on the wall clock even in lockstep) take the newest run time seen so far. Not thread-safe.
class RunClock {
 public:
  explicit RunClock(bool lockstep) : lockstep_(lockstep) {}
  /// The log time of a sample of `type` stamped `stamp_ns`.
  std::uint64_t LogTime(msg::MessageType type, std::uint64_t stamp_ns);

 private:
  bool lockstep_;
  std::uint64_t newest_ns_ = 0;
};

/// Counters of one recorded topic.
struct TopicStats {
  std::string topic;
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;  ///< CDR payload bytes
  int matched_writers = 0;
  int expected_writers = 0;
  LossCounter loss;
};

/// Records the selected topics of one DDS domain into an MCAP file.
class Recorder {
 public:
  /// Opens the output and creates the readers; throws imp::Error or TransportError.
  Recorder(transport::Participant& participant, const contract::QosProfile& qos,
           RecorderOptions options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// True once every topic has matched at least the writers the paper's system has on it.
  bool AllMatched() const;
  /// Waits up to `timeout` for samples and writes everything queued; returns messages written.
  std::size_t Pump(std::chrono::nanoseconds timeout);
  /// Deletes the readers, writes what is still queued, the lost-sample counts (metadata record
  /// "lost_samples") and the summary, and closes the file. Idempotent.
  void Finish();

  /// Per-topic counters (matched writers refreshed).
  std::vector<TopicStats> Stats() const;
  std::uint64_t messages() const { return messages_; }
  std::uint64_t bytes() const { return bytes_; }
  std::uint64_t lost() const;
  /// Samples the recorder itself dropped because its queue was full.
  std::uint64_t dropped() const;
  const std::vector<std::string>& paths() const { return writer_.paths(); }

 private:
  struct Sample {
    std::uint16_t channel;
    std::uint64_t seq;
    std::uint64_t log_time_ns;  ///< set by Enqueue (RunClock)
    msg::MessageType type;
    std::uint64_t stamp_ns;         ///< header.stamp_ns
    std::uint64_t receive_time_ns;  ///< system clock, ns since the epoch: the publish time
    std::string source;
    std::vector<std::uint8_t> data;
  };
  struct TopicReader;
  template <class T>
  struct TypedReader;
  void Enqueue(Sample sample);
  std::size_t WriteQueued();

  RecorderOptions options_;
  mcap::Writer writer_;
  std::vector<TopicStats> stats_;  // by channel id
  std::vector<std::unique_ptr<TopicReader>> readers_;
  mutable std::mutex mutex_;
  std::condition_variable queued_;
  std::deque<Sample> queue_;
  std::uint64_t queue_bytes_ = 0;
  RunClock run_clock_;  // under mutex_, in arrival order
  std::uint64_t dropped_ = 0;
  std::uint64_t messages_ = 0;
  std::uint64_t bytes_ = 0;
  bool finished_ = false;
};

}  // namespace imp::record
