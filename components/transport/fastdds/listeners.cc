// Status bookkeeping of the Fast DDS listeners (cumulative totals as reported by Fast DDS).

#include "listeners.h"

#include <cstring>

namespace imp::transport::fastdds_backend {

namespace dds = eprosima::fastdds::dds;

namespace {

// The reader's handle of a matched writer: any 8 bytes that differ between writers (the
// entity id and the end of the prefix).
std::uint64_t HandleOf(const Guid& guid) {
  std::uint64_t h = 0;
  std::memcpy(&h, guid.bytes.data() + 8, sizeof(h));
  return h;
}

}  // namespace

Guid GuidOf(const eprosima::fastrtps::rtps::InstanceHandle_t& handle) {
  Guid guid;
  std::memcpy(guid.bytes.data(), handle.value, guid.bytes.size());
  return guid;
}

void WriterListener::on_publication_matched(dds::DataWriter*,
                                            const dds::PublicationMatchedStatus& s) {
  board_.Update([&](WriterStatus& w) { w.matched_readers = s.current_count; });
}

void WriterListener::on_offered_deadline_missed(dds::DataWriter*,
                                                const dds::OfferedDeadlineMissedStatus& s) {
  board_.Update([&](WriterStatus& w) { w.offered_deadline_missed = s.total_count; });
}

void WriterListener::on_liveliness_lost(dds::DataWriter*, const dds::LivelinessLostStatus& s) {
  board_.Update([&](WriterStatus& w) { w.liveliness_lost = s.total_count; });
}

void WriterListener::on_offered_incompatible_qos(dds::DataWriter*,
                                                 const dds::OfferedIncompatibleQosStatus& s) {
  board_.Update([&](WriterStatus& w) { w.incompatible_qos = s.total_count; });
}

void ReaderListener::on_data_available(dds::DataReader* reader) {
  if (on_data_) on_data_(reader);
}

void ReaderListener::on_subscription_matched(dds::DataReader*,
                                             const dds::SubscriptionMatchedStatus& s) {
  const Guid writer = GuidOf(s.last_publication_handle);
  board_.Update([&](ReaderStatus& r) {
    r.matched_writers = s.current_count;
    if (s.current_count_change > 0) r.ListWriter({writer, HandleOf(writer)});
    if (s.current_count_change < 0) r.UnlistWriter(HandleOf(writer));
  });
}

void ReaderListener::on_requested_deadline_missed(dds::DataReader*,
                                                  const dds::RequestedDeadlineMissedStatus& s) {
  board_.Update([&](ReaderStatus& r) { r.requested_deadline_missed = s.total_count; });
}

void ReaderListener::on_liveliness_changed(dds::DataReader*,
                                           const dds::LivelinessChangedStatus& s) {
  board_.Update([&](ReaderStatus& r) {
    ++r.liveliness_changed;
    r.alive_writers = s.alive_count;
    if (s.not_alive_count_change > 0) r.liveliness_lost += s.not_alive_count_change;
  });
}

void ReaderListener::on_sample_lost(dds::DataReader*, const dds::SampleLostStatus& s) {
  board_.Update([&](ReaderStatus& r) { r.samples_lost = s.total_count; });
}

void ReaderListener::on_sample_rejected(dds::DataReader*, const dds::SampleRejectedStatus& s) {
  board_.Update([&](ReaderStatus& r) { r.samples_rejected = s.total_count; });
}

void ReaderListener::on_requested_incompatible_qos(dds::DataReader*,
                                                   const dds::RequestedIncompatibleQosStatus& s) {
  board_.Update([&](ReaderStatus& r) { r.incompatible_qos = s.total_count; });
}

}  // namespace imp::transport::fastdds_backend
