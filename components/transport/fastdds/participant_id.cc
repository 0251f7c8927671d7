// Process-wide reservation of Fast DDS participant ids, checked against the host's UDP ports.

#include "participant_id.h"

#include <fcntl.h>
#include <netinet/in.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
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

/// Opens and locks (flock, exclusive, blocking) the id lock file of this process's network
/// namespace and `domain_id`; -1 if it cannot (then only the in-process reservation holds).
int LockHostIds(int domain_id) {
  struct stat ns {};
  const unsigned long long netns =
      ::stat("/proc/self/ns/net", &ns) == 0 ? static_cast<unsigned long long>(ns.st_ino) : 0;
  const std::string path =
      "/tmp/imp_fastdds_ids_" + std::to_string(netns) + "_" + std::to_string(domain_id) + ".lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) return -1;
  ::fchmod(fd, 0666);  // another user's process on this host takes the same lock
  while (::flock(fd, LOCK_EX) != 0) {
    if (errno != EINTR) {
      ::close(fd);
      return -1;
    }
  }
  return fd;
}

}  // namespace

ParticipantIdLease::ParticipantIdLease(int domain_id, int max_ids) : id_(-1) {
  std::lock_guard<std::mutex> lock(IdMutex());
  lock_fd_ = LockHostIds(domain_id);  // held until Bound(): no other process probes meanwhile
  for (int id = 0; id < max_ids; ++id) {
    if (IdsInUse().count(id) != 0) continue;
    const int meta_port = detail::DiscoveryUnicastPort(domain_id, id);
    if (UdpPortFree(meta_port) && UdpPortFree(meta_port + 1)) {  // metatraffic and user unicast
      id_ = id;
      IdsInUse().insert(id);
      return;
    }
  }
  Bound();
  throw TransportError("no free Fast DDS participant index below " + std::to_string(max_ids) +
                       " on domain " + std::to_string(domain_id) +
                       " (raise max_participants_per_host)");
}

void ParticipantIdLease::Bound() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // closing releases the flock
  lock_fd_ = -1;
}

ParticipantIdLease::~ParticipantIdLease() {
  Bound();
  std::lock_guard<std::mutex> lock(IdMutex());
  IdsInUse().erase(id_);
}

}  // namespace imp::transport::fastdds_backend
