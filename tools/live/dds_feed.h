#pragma once
// The DDS side of imp_live: one reader per topic of the contract's topic table (the recorder's
// reader QoS, see record::RecorderQos), each sample serialised back to its CDR bytes and handed
// to the LiveServer's bounded client queues from the middleware's callback. Nothing here waits.
// Each message goes out at the recorder's log time (record::RunClock: its stamp, the run's
// time), so that the live view and a recording of the same run share one time axis.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "imp/contract/qos_profile.h"
#include "imp/contract/topic_table.h"
#include "imp/transport/transport.h"
#include "live/foxglove_protocol.h"
#include "live/live_server.h"
#include "record/loss_counter.h"
#include "record/recorder.h"

namespace imp::live {

/// The channels imp_live advertises for `topics`: ids 1, 2, ... in table order, the CDR of the
/// contract and the whole IDL of the contract as each channel's omgidl schema (as imp_record
/// writes them into MCAP).
std::vector<Channel> ChannelsOf(const std::vector<contract::TopicInfo>& topics);

/// Feeds `server` from `participant` while it exists: channel i + 1 is `topics[i]`. `lockstep`:
/// the run's time is simulated (see record::RunClock).
class DdsFeed {
 public:
  DdsFeed(transport::Participant& participant, const contract::QosProfile& qos,
          const std::vector<contract::TopicInfo>& topics, LiveServer& server, bool lockstep);
  ~DdsFeed();
  DdsFeed(const DdsFeed&) = delete;
  DdsFeed& operator=(const DdsFeed&) = delete;

  /// Samples received on all topics (whether or not a client wanted them).
  std::uint64_t received() const { return received_; }
  /// Samples that never reached imp_live (header.seq gaps, as the recorder counts them): lost
  /// on the way (a best-effort topic, a receive buffer overrun), not dropped at a client queue.
  std::uint64_t lost() const;

 private:
  struct TopicReader;
  template <class T>
  struct TypedReader;
  std::vector<std::unique_ptr<TopicReader>> readers_;
  std::atomic<std::uint64_t> received_{0};
  mutable std::mutex mutex_;
  std::vector<record::LossCounter> loss_;  // per topic, under mutex_
  record::RunClock run_clock_;             // under mutex_
};

}  // namespace imp::live
