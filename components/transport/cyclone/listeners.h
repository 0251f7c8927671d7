#pragma once

// Cyclone DDS listeners (C callbacks) that copy communication statuses into a StatusBoard.

#include <dds/dds.h>

#include <memory>

#include "imp/transport/status.h"

namespace imp::transport::cyclone_backend {

/// Owning pointer to a dds_listener_t.
struct ListenerDeleter {
  void operator()(dds_listener_t* listener) const { dds_delete_listener(listener); }
};
using ListenerPtr = std::unique_ptr<dds_listener_t, ListenerDeleter>;

/// The GUID of the writer that `reader` knows by `handle` (zero if it is no longer matched).
Guid GuidOfPublication(dds_entity_t reader, dds_instance_handle_t handle);

/// A reader's last few writers by handle, so that a sample's origin costs no allocation.
class WriterGuids {
 public:
  Guid Of(dds_entity_t reader, dds_instance_handle_t handle);

 private:
  static constexpr int kSize = 4;
  dds_instance_handle_t handles_[kSize] = {};
  Guid guids_[kSize];
  int next_ = 0;
};

/// Listener whose callbacks update `board` (which must outlive the writer).
ListenerPtr MakeWriterListener(StatusBoard<WriterStatus>* board);

/// Listener whose callbacks update `board`; if `on_data` is set it is called with `data_arg`
/// whenever data is available.
ListenerPtr MakeReaderListener(StatusBoard<ReaderStatus>* board, dds_on_data_available_fn on_data,
                               void* data_arg);

}  // namespace imp::transport::cyclone_backend
