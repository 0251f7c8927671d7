// ParticipantIdLease across processes: processes that lease at the same moment get distinct
// Fast DDS participant ids (before the host-wide lock, several got the same id, and Fast DDS
// silently moved their sockets to other ids' ports).

#include "fastdds/participant_id.h"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <set>
#include <vector>

#include "src/common.h"

namespace imp::transport::fastdds_backend {
namespace {

/// A UDP socket bound to `port` on every address (what Fast DDS binds after the lease); -1 if
/// the port is taken.
int BindUdp(int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

TEST(ParticipantIdLease, ProcessesStartedTogetherGetDistinctIds) {
  constexpr int kDomain = 229, kProcesses = 5;
  int ids[2], release[2];
  ASSERT_EQ(::pipe(ids), 0);
  ASSERT_EQ(::pipe(release), 0);
  std::vector<pid_t> children;
  for (int i = 0; i < kProcesses; ++i) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      // Lease, then bind the two unicast ports as the participant would, then report the id
      // (-1: a port of the leased id was taken) and keep the ports until the parent is done.
      ::close(release[1]);  // else the parent's close could never end the read below
      ::close(ids[0]);
      int id = -1;
      try {
        ParticipantIdLease lease(kDomain, 10);
        const int port = detail::DiscoveryUnicastPort(kDomain, lease.id());
        const int meta = BindUdp(port), user = BindUdp(port + 1);
        lease.Bound();
        id = meta >= 0 && user >= 0 ? lease.id() : -1;
        if (::write(ids[1], &id, sizeof id) != sizeof id) _exit(3);
        char c;
        if (::read(release[0], &c, 1) < 0) _exit(4);
      } catch (...) {
        _exit(2);
      }
      _exit(0);
    }
    children.push_back(pid);
  }
  std::set<int> seen;
  for (int i = 0; i < kProcesses; ++i) {
    int id = -2;
    ASSERT_EQ(::read(ids[0], &id, sizeof id), static_cast<ssize_t>(sizeof id));
    EXPECT_GE(id, 0) << "a leased id's port was already bound by another process";
    EXPECT_TRUE(seen.insert(id).second) << "id " << id << " leased twice";
  }
  ::close(release[1]);  // every child's read returns: they exit
  for (pid_t pid : children) {
    int ws = 0;
    ::waitpid(pid, &ws, 0);
    EXPECT_TRUE(WIFEXITED(ws) && WEXITSTATUS(ws) == 0);
  }
}

}  // namespace
}  // namespace imp::transport::fastdds_backend
