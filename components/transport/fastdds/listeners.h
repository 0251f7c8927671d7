#pragma once

// Fast DDS listeners that copy communication statuses into a StatusBoard.

#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <functional>

#include "imp/transport/status.h"

namespace imp::transport::fastdds_backend {

/// A writer's GUID from its instance handle (Fast DDS: the handle holds the GUID's 16 bytes).
Guid GuidOf(const eprosima::fastrtps::rtps::InstanceHandle_t& handle);

/// Records matches, offered-deadline misses, lost liveliness and QoS mismatches of a writer.
class WriterListener final : public eprosima::fastdds::dds::DataWriterListener {
 public:
  explicit WriterListener(StatusBoard<WriterStatus>& board) : board_(board) {}

  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override;
  void on_offered_deadline_missed(
      eprosima::fastdds::dds::DataWriter*,
      const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& s) override;
  void on_liveliness_lost(eprosima::fastdds::dds::DataWriter*,
                          const eprosima::fastdds::dds::LivelinessLostStatus& s) override;
  void on_offered_incompatible_qos(
      eprosima::fastdds::dds::DataWriter*,
      const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& s) override;

 private:
  StatusBoard<WriterStatus>& board_;
};

/// Records the statuses of a reader and forwards data-available events to `on_data`.
class ReaderListener final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  ReaderListener(StatusBoard<ReaderStatus>& board,
                 std::function<void(eprosima::fastdds::dds::DataReader*)> on_data)
      : board_(board), on_data_(std::move(on_data)) {}

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override;
  void on_requested_deadline_missed(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& s) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override;
  void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                      const eprosima::fastdds::dds::SampleLostStatus& s) override;
  void on_sample_rejected(eprosima::fastdds::dds::DataReader*,
                          const eprosima::fastdds::dds::SampleRejectedStatus& s) override;
  void on_requested_incompatible_qos(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override;

 private:
  StatusBoard<ReaderStatus>& board_;
  std::function<void(eprosima::fastdds::dds::DataReader*)> on_data_;
};

}  // namespace imp::transport::fastdds_backend
