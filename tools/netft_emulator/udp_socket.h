#pragma once
// A UDP socket bound to an IPv4 address and port, for the emulated boxes (imp_netft_emulator,
// imp_udp_image_emulator); throws imp::Error naming what failed.

#include <string>

namespace imp::tools {

/// The socket's descriptor (close it when done).
int BindUdpSocket(const std::string& address, int port);

}  // namespace imp::tools
