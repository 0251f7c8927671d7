// Status bookkeeping of the Cyclone listeners (cumulative totals as reported by Cyclone).

#include "listeners.h"

namespace imp::transport::cyclone_backend {
namespace {

StatusBoard<WriterStatus>& WriterBoard(void* arg) {
  return *static_cast<StatusBoard<WriterStatus>*>(arg);
}

StatusBoard<ReaderStatus>& ReaderBoard(void* arg) {
  return *static_cast<StatusBoard<ReaderStatus>*>(arg);
}

void OnPublicationMatched(dds_entity_t, const dds_publication_matched_status_t s, void* arg) {
  WriterBoard(arg).Update(
      [&](WriterStatus& w) { w.matched_readers = static_cast<int>(s.current_count); });
}

void OnOfferedDeadlineMissed(dds_entity_t, const dds_offered_deadline_missed_status_t s,
                             void* arg) {
  WriterBoard(arg).Update([&](WriterStatus& w) { w.offered_deadline_missed = s.total_count; });
}

void OnLivelinessLost(dds_entity_t, const dds_liveliness_lost_status_t s, void* arg) {
  WriterBoard(arg).Update([&](WriterStatus& w) { w.liveliness_lost = s.total_count; });
}

void OnOfferedIncompatibleQos(dds_entity_t, const dds_offered_incompatible_qos_status_t s,
                              void* arg) {
  WriterBoard(arg).Update([&](WriterStatus& w) { w.incompatible_qos = s.total_count; });
}

void OnSubscriptionMatched(dds_entity_t reader, const dds_subscription_matched_status_t s,
                           void* arg) {
  Guid writer;
  if (s.current_count_change > 0) writer = GuidOfPublication(reader, s.last_publication_handle);
  ReaderBoard(arg).Update([&](ReaderStatus& r) {
    r.matched_writers = static_cast<int>(s.current_count);
    if (s.current_count_change > 0) r.ListWriter({writer, s.last_publication_handle});
    if (s.current_count_change < 0) r.UnlistWriter(s.last_publication_handle);
  });
}

void OnRequestedDeadlineMissed(dds_entity_t, const dds_requested_deadline_missed_status_t s,
                               void* arg) {
  ReaderBoard(arg).Update([&](ReaderStatus& r) { r.requested_deadline_missed = s.total_count; });
}

void OnLivelinessChanged(dds_entity_t, const dds_liveliness_changed_status_t s, void* arg) {
  ReaderBoard(arg).Update([&](ReaderStatus& r) {
    ++r.liveliness_changed;
    r.alive_writers = static_cast<int>(s.alive_count);
    if (s.not_alive_count_change > 0) r.liveliness_lost += s.not_alive_count_change;
  });
}

void OnSampleLost(dds_entity_t, const dds_sample_lost_status_t s, void* arg) {
  ReaderBoard(arg).Update([&](ReaderStatus& r) { r.samples_lost = s.total_count; });
}

void OnSampleRejected(dds_entity_t, const dds_sample_rejected_status_t s, void* arg) {
  ReaderBoard(arg).Update([&](ReaderStatus& r) { r.samples_rejected = s.total_count; });
}

void OnRequestedIncompatibleQos(dds_entity_t, const dds_requested_incompatible_qos_status_t s,
                                void* arg) {
  ReaderBoard(arg).Update([&](ReaderStatus& r) { r.incompatible_qos = s.total_count; });
}

}  // namespace

Guid GuidOfPublication(dds_entity_t reader, dds_instance_handle_t handle) {
  Guid guid;
  dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader, handle);
  if (endpoint == nullptr) return guid;
  static_assert(sizeof(endpoint->key.v) == 16, "an RTPS GUID has 16 bytes");
  for (std::size_t i = 0; i < guid.bytes.size(); ++i) guid.bytes[i] = endpoint->key.v[i];
  dds_builtintopic_free_endpoint(endpoint);
  return guid;
}

Guid WriterGuids::Of(dds_entity_t reader, dds_instance_handle_t handle) {
  for (int i = 0; i < kSize; ++i) {
    if (handles_[i] == handle && handle != 0) return guids_[i];
  }
  const Guid guid = GuidOfPublication(reader, handle);
  handles_[next_] = handle;
  guids_[next_] = guid;
  next_ = (next_ + 1) % kSize;
  return guid;
}

ListenerPtr MakeWriterListener(StatusBoard<WriterStatus>* board) {
  ListenerPtr listener(dds_create_listener(board));
  dds_lset_publication_matched(listener.get(), OnPublicationMatched);
  dds_lset_offered_deadline_missed(listener.get(), OnOfferedDeadlineMissed);
  dds_lset_liveliness_lost(listener.get(), OnLivelinessLost);
  dds_lset_offered_incompatible_qos(listener.get(), OnOfferedIncompatibleQos);
  return listener;
}

ListenerPtr MakeReaderListener(StatusBoard<ReaderStatus>* board, dds_on_data_available_fn on_data,
                               void* data_arg) {
  ListenerPtr listener(dds_create_listener(board));
  dds_lset_subscription_matched(listener.get(), OnSubscriptionMatched);
  dds_lset_requested_deadline_missed(listener.get(), OnRequestedDeadlineMissed);
  dds_lset_liveliness_changed(listener.get(), OnLivelinessChanged);
  dds_lset_sample_lost(listener.get(), OnSampleLost);
  dds_lset_sample_rejected(listener.get(), OnSampleRejected);
  dds_lset_requested_incompatible_qos(listener.get(), OnRequestedIncompatibleQos);
  if (on_data != nullptr) {
    // The data callback needs a different argument than the status callbacks.
    dds_lset_data_available_arg(listener.get(), on_data, data_arg, true);
  }
  return listener;
}

}  // namespace imp::transport::cyclone_backend
