// The process-wide count of refused remote participants (refusals.h).

#include "imp/transport/refusals.h"

#include <cstdio>
#include <mutex>

namespace imp::transport {
namespace {

std::mutex mutex;
Refusals refusals;

}  // namespace

Refusals RefusedParticipants() {
  std::lock_guard<std::mutex> lock(mutex);
  return refusals;
}

void detail::CountRefusal(const std::string& participant, const std::string& remote) {
  std::uint64_t count = 0;
  {
    std::lock_guard<std::mutex> lock(mutex);
    count = ++refusals.count;
    refusals.last = remote;
  }
  std::fprintf(stderr,
               "%s: DDS Security: refused remote participant %s (authentication or permissions "
               "failed; %llu refused so far)\n",
               participant.c_str(), remote.c_str(), static_cast<unsigned long long>(count));
}

}  // namespace imp::transport
