// Status bookkeeping of the Fast DDS listeners (cumulative totals as reported by Fast DDS).

#include "listeners.h"

namespace imp::transport::fastdds_backend {

namespace dds = eprosima::fastdds::dds;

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
  board_.Update([&](ReaderStatus& r) { r.matched_writers = s.current_count; });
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
