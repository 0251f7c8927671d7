#pragma once
// Reading a file named by a user: only a regular file of bounded size, so that a directory,
// /dev/zero, a FIFO or a huge file gets a clear error instead of an exception from the stream
// library, an endless read or a hang on open.

#include <cstdint>
#include <string>
#include <vector>

namespace imp {

/// Throws imp::Error "<path>: <reason>" unless `path` names an existing regular file of at most
/// `max_bytes` bytes (the check of a command-line path before anything starts).
void CheckRegularFile(const std::string& path, std::uint64_t max_bytes);

/// The whole content of `path` after the checks of CheckRegularFile, made on the opened file
/// (opened non-blocking, so a FIFO does not wait for a writer); throws imp::Error otherwise.
std::string ReadRegularFile(const std::string& path, std::uint64_t max_bytes);
/// As ReadRegularFile, as bytes.
std::vector<std::uint8_t> ReadRegularFileBytes(const std::string& path, std::uint64_t max_bytes);

/// "1 MiB", "4 GiB", or the number of bytes, for messages about a size limit.
std::string ByteSize(std::uint64_t bytes);

}  // namespace imp
