// Vendor names as used on command lines and in configuration files.

#include <string>

#include "imp/transport/transport.h"

namespace imp::transport {

Vendor ParseVendor(std::string_view name) {
  if (name == "fastdds") return Vendor::kFastDds;
  if (name == "cyclone") return Vendor::kCyclone;
  throw TransportError("unknown DDS vendor '" + std::string(name) +
                       "' (expected 'fastdds' or 'cyclone')");
}

std::string_view ToString(Vendor vendor) {
  return vendor == Vendor::kFastDds ? "fastdds" : "cyclone";
}

}  // namespace imp::transport
