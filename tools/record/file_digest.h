#pragma once
// SHA-256 of a file, for the provenance imp_record writes (the configuration a run used).

#include <string>

namespace imp::record {

/// Lower-case hex SHA-256 of the bytes of `path` (what `sha256sum` prints); throws imp::Error
/// naming the file if it cannot be read.
std::string Sha256OfFile(const std::string& path);

/// The current system time as ISO 8601 UTC, e.g. "2026-12-21T00:40:05Z".
std::string UtcNow();

}  // namespace imp::record
