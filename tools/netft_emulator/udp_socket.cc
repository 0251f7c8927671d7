#include "netft_emulator/udp_socket.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "imp/error.h"

namespace imp::tools {

int BindUdpSocket(const std::string& address, int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1) {
    throw Error("--bind: '" + address + "' is not an IPv4 address");
  }
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw Error(std::string("socket: ") + std::strerror(errno));
  if (bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof(a)) != 0) {
    const std::string why = std::strerror(errno);
    close(fd);
    throw Error("cannot bind " + address + ":" + std::to_string(port) + ": " + why);
  }
  return fd;
}

std::optional<std::size_t> ReceiveDatagram(int fd, std::uint8_t* buffer, std::size_t size,
                                           int timeout_ms, sockaddr_in* from) {
  pollfd p{fd, POLLIN, 0};
  if (poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
  socklen_t len = sizeof(*from);
  const ssize_t n =
      recvfrom(fd, buffer, size, MSG_TRUNC | MSG_DONTWAIT, reinterpret_cast<sockaddr*>(from), &len);
  if (n < 0) return std::nullopt;
  const auto got = static_cast<std::size_t>(n);
  return got <= size ? got : 0;
}

}  // namespace imp::tools
