// Process-wide reservation of Fast DDS participant ids, checked against the host's UDP ports.

#include "participant_id.h"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <mutex>
#include <set>
#include <string>

#include "../src/common.h"

namespace imp::transport::fastdds_backend {
namespace {

std::mutex& IdMutex() {
  static std::mutex mutex;
  return mutex;
}

std::set<int>& IdsInUse() {
  static std::set<int> ids;
  return ids;
}

/// True if nothing on this host is bound to UDP `port` (probe on INADDR_ANY, no SO_REUSEADDR).
bool UdpPortFree(int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  const bool free = ::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0;
  ::close(fd);
  return free;
}

}  // namespace

ParticipantIdLease::ParticipantIdLease(int domain_id, int max_ids) : id_(-1) {
  std::lock_guard<std::mutex> lock(IdMutex());
  for (int id = 0; id < max_ids; ++id) {
    if (IdsInUse().count(id) != 0) continue;
    const int meta_port = detail::DiscoveryUnicastPort(domain_id, id);
    if (UdpPortFree(meta_port) && UdpPortFree(meta_port + 1)) {  // metatraffic and user unicast
      id_ = id;
      IdsInUse().insert(id);
      return;
    }
  }
  throw TransportError("no free Fast DDS participant index below " + std::to_string(max_ids) +
                       " on domain " + std::to_string(domain_id) +
                       " (raise max_participants_per_host)");
}

ParticipantIdLease::~ParticipantIdLease() {
  std::lock_guard<std::mutex> lock(IdMutex());
  IdsInUse().erase(id_);
}

}  // namespace imp::transport::fastdds_backend
