#pragma once

// Chunk compression with libzstd and liblz4 (frame format). Internal to imp::mcap.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "imp/mcap/mcap.h"

namespace imp::mcap::detail {

/// Compresses `data` with `compression` (kNone copies); zstd at `zstd_level`.
std::vector<std::uint8_t> Compress(Compression compression, int zstd_level,
                                   const std::vector<std::uint8_t>& data);

/// Decompresses `size` bytes compressed with the MCAP compression string `compression` into
/// exactly `uncompressed_size` bytes; on any failure returns false and sets `*error`.
bool Decompress(const std::string& compression, const std::uint8_t* data, std::size_t size,
                std::uint64_t uncompressed_size, std::vector<std::uint8_t>* out,
                std::string* error);

}  // namespace imp::mcap::detail
