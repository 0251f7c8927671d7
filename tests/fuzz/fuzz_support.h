#pragma once
// Shared pieces of the libFuzzer harnesses: invariant checks that abort (so that libFuzzer saves
// the input as a crash), the error-message contract of configuration loaders, and a private
// temporary file for loaders that take a path.

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <regex>
#include <string>

namespace imp::fuzz {

/// Aborts with `what` unless `ok`: an invariant of the harness was broken.
inline void Check(bool ok, const std::string& what) {
  if (ok) return;
  std::fprintf(stderr, "INVARIANT BROKEN: %s\n", what.c_str());
  std::abort();
}

/// Whether the bytes start with the 8-byte MCAP magic (https://mcap.dev/spec).
inline bool HasMcapMagic(const std::uint8_t* data, std::size_t size) {
  static const std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
  return size >= 8 && std::memcmp(data, kMagic, 8) == 0;
}

/// Writes `size` bytes to this process's own temporary file ending in `suffix`; returns its path.
inline std::string WriteTempFile(const std::uint8_t* data, std::size_t size,
                                 const std::string& suffix) {
  const std::string path = "/tmp/imp_fuzz_" + std::to_string(::getpid()) + suffix;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

/// The contract of every configuration error: it names the file and, for anything found inside
/// the file, "file:line:col: " (a path of keys follows wherever the error is at a key).
inline bool IsLocatedConfigError(const std::string& message) {
  static const std::regex located(":[0-9]+:[0-9]+: ");
  static const std::regex unreadable(
      ": (cannot open: .*|not a regular file \\(a [a-zA-Z]+\\)|not a regular file|"
      "[0-9]+ bytes, larger than the limit of 1 MiB|"
      "a second YAML document: a configuration file holds exactly one)$");
  return std::regex_search(message, located) || std::regex_search(message, unreadable);
}

/// Reads the next fixed-size record of plain values (little-endian, as tests/fuzz/make_seeds.py
/// writes them) from [*p, end); false when fewer bytes than a record are left.
template <class T>
bool NextRecord(const std::uint8_t** p, const std::uint8_t* end, T* out) {
  if (end - *p < static_cast<std::ptrdiff_t>(sizeof(T))) return false;
  std::memcpy(out, *p, sizeof(T));
  *p += sizeof(T);
  return true;
}

/// `v` if it is finite and within ±bound, else 0: for values a harness needs plausible.
inline double Plausible(double v, double bound) { return std::abs(v) <= bound ? v : 0.0; }

}  // namespace imp::fuzz
