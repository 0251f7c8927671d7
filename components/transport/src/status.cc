// The writer list of ReaderStatus and GUID text.

#include "imp/transport/status.h"

#include <cstdio>

namespace imp::transport {

std::string ToString(const Guid& guid) {
  char text[40];
  char* p = text;
  for (std::size_t i = 0; i < guid.bytes.size(); ++i) {
    if (i > 0 && i % 4 == 0) *p++ = '.';
    p += std::snprintf(p, 3, "%02x", guid.bytes[i]);
  }
  return std::string(text, p);
}

void ReaderStatus::ListWriter(const MatchedWriter& w) {
  for (int i = 0; i < listed_writers; ++i) {
    if (writers[i].guid == w.guid) return;
  }
  if (listed_writers < kListedWriters) writers[listed_writers++] = w;
}

void ReaderStatus::UnlistWriter(std::uint64_t handle) {
  for (int i = 0; i < listed_writers; ++i) {
    if (writers[i].handle != handle) continue;
    for (int j = i + 1; j < listed_writers; ++j) writers[j - 1] = writers[j];
    writers[--listed_writers] = MatchedWriter{};
    return;
  }
}

}  // namespace imp::transport
