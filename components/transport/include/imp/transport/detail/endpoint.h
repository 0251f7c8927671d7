#pragma once

// Type-erased endpoint interfaces implemented by the DDS backends. Application code uses the typed
// Writer<T> / Reader<T> wrappers in transport.h instead.

#include <functional>

#include "imp/transport/status.h"

namespace imp::transport::detail {

/// Called by a reader for every valid sample, with its writer; the pointer refers to the value
/// type of the reader.
using UntypedCallback = std::function<void(const void*, const SampleOrigin&)>;

/// A DDS data writer for one value type; `Write` receives a pointer to that value type.
class WriterImpl {
 public:
  virtual ~WriterImpl() = default;
  virtual void Write(const void* value) = 0;
  const StatusBoard<WriterStatus>& Board() const { return board_; }

 protected:
  StatusBoard<WriterStatus> board_;
};

/// A DDS data reader for one value type; `TakeLatest` fills a value of that type.
class ReaderImpl {
 public:
  virtual ~ReaderImpl() = default;
  /// Takes every available sample and stores the newest valid one in *out; false if none.
  virtual bool TakeLatest(void* out) = 0;
  const StatusBoard<ReaderStatus>& Board() const { return board_; }

 protected:
  StatusBoard<ReaderStatus> board_;
};

}  // namespace imp::transport::detail
