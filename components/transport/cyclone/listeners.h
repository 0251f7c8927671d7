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

/// Listener whose callbacks update `board` (which must outlive the writer).
ListenerPtr MakeWriterListener(StatusBoard<WriterStatus>* board);

/// Listener whose callbacks update `board`; if `on_data` is set it is called with `data_arg`
/// whenever data is available.
ListenerPtr MakeReaderListener(StatusBoard<ReaderStatus>* board, dds_on_data_available_fn on_data,
                               void* data_arg);

}  // namespace imp::transport::cyclone_backend
