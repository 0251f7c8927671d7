#pragma once
// A UDP socket bound to an IPv4 address and port, for the emulated boxes (imp_netft_emulator,
// imp_udp_image_emulator); throws imp::Error naming what failed.

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace imp::tools {

/// The socket's descriptor (close it when done).
int BindUdpSocket(const std::string& address, int port);

/// Waits up to `timeout_ms` for a datagram on `fd` and takes it into `buffer` (`size` bytes)
/// with its sender in `*from`: its length, 0 for one longer than `size` (never half-read), none
/// if nothing came.
std::optional<std::size_t> ReceiveDatagram(int fd, std::uint8_t* buffer, std::size_t size,
                                           int timeout_ms, sockaddr_in* from);

}  // namespace imp::tools
