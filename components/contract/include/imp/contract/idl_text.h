#pragma once
// The text of idl/impedance.idl, embedded at build time (the MCAP "omgidl" schema data).

#include <string_view>

namespace imp::contract {

/// The full text of idl/impedance.idl.
std::string_view ImpedanceIdl();

}  // namespace imp::contract
