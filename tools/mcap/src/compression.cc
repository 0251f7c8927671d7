// zstd and lz4 (frame) chunk compression for MCAP.

#include "compression.h"

#include <lz4frame.h>
#include <zstd.h>

#include "imp/error.h"

namespace imp::mcap {

std::string_view ToString(Compression compression) {
  switch (compression) {
    case Compression::kNone:
      return "";
    case Compression::kZstd:
      return "zstd";
    case Compression::kLz4:
      return "lz4";
  }
  return "";
}

Compression ParseCompression(std::string_view name) {
  if (name.empty() || name == "none") return Compression::kNone;
  if (name == "zstd") return Compression::kZstd;
  if (name == "lz4") return Compression::kLz4;
  throw Error("unknown compression '" + std::string(name) + "' (expected none, zstd or lz4)");
}

namespace detail {
namespace {

// A corrupt chunk may claim any uncompressed size; refuse to allocate beyond this.
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{1} << 31;

}  // namespace

std::vector<std::uint8_t> Compress(Compression compression, int zstd_level,
                                   const std::vector<std::uint8_t>& data) {
  std::vector<std::uint8_t> out;
  switch (compression) {
    case Compression::kNone:
      return data;
    case Compression::kZstd: {
      out.resize(ZSTD_compressBound(data.size()));
      const std::size_t n =
          ZSTD_compress(out.data(), out.size(), data.data(), data.size(), zstd_level);
      if (ZSTD_isError(n)) throw Error(std::string("zstd compression: ") + ZSTD_getErrorName(n));
      out.resize(n);
      return out;
    }
    case Compression::kLz4: {
      LZ4F_preferences_t prefs{};
      prefs.frameInfo.contentSize = data.size();
      out.resize(LZ4F_compressFrameBound(data.size(), &prefs));
      const std::size_t n =
          LZ4F_compressFrame(out.data(), out.size(), data.data(), data.size(), &prefs);
      if (LZ4F_isError(n)) throw Error(std::string("lz4 compression: ") + LZ4F_getErrorName(n));
      out.resize(n);
      return out;
    }
  }
  return out;
}

bool Decompress(const std::string& compression, const std::uint8_t* data, std::size_t size,
                std::uint64_t uncompressed_size, std::vector<std::uint8_t>* out,
                std::string* error) {
  if (uncompressed_size > kMaxChunkBytes) {
    *error = "chunk claims " + std::to_string(uncompressed_size) + " uncompressed bytes";
    return false;
  }
  // Check what the frame header declares before allocating what a corrupt chunk claims.
  if (compression == "zstd") {
    const unsigned long long declared = ZSTD_getFrameContentSize(data, size);
    if (declared == ZSTD_CONTENTSIZE_ERROR) {
      *error = "zstd: not a zstd frame";
      return false;
    }
    if (declared != ZSTD_CONTENTSIZE_UNKNOWN && declared != uncompressed_size) {
      *error = "zstd frame holds " + std::to_string(declared) + " bytes, chunk header says " +
               std::to_string(uncompressed_size);
      return false;
    }
  }
  if (compression.empty()) {
    if (size != uncompressed_size) {
      *error = "uncompressed chunk of " + std::to_string(size) + " bytes, header says " +
               std::to_string(uncompressed_size);
      return false;
    }
    out->assign(data, data + size);
    return true;
  }
  if (compression == "zstd") {
    out->assign(static_cast<std::size_t>(uncompressed_size), 0);
    const std::size_t n = ZSTD_decompress(out->data(), out->size(), data, size);
    if (ZSTD_isError(n)) {
      *error = std::string("zstd: ") + ZSTD_getErrorName(n);
      return false;
    }
    if (n != uncompressed_size) {
      *error = "zstd chunk decompressed to " + std::to_string(n) + " bytes, header says " +
               std::to_string(uncompressed_size);
      return false;
    }
    return true;
  }
  if (compression == "lz4") {
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
      *error = "lz4: cannot create a decompression context";
      return false;
    }
    std::size_t in_pos = 0;
    std::size_t out_pos = 0;
    std::size_t hint = 1;
    LZ4F_frameInfo_t info{};
    std::size_t header_n = size;
    hint = LZ4F_getFrameInfo(ctx, &info, data, &header_n);
    if (LZ4F_isError(hint) || (info.contentSize != 0 && info.contentSize != uncompressed_size)) {
      *error = LZ4F_isError(hint)
                   ? std::string("lz4: ") + LZ4F_getErrorName(hint)
                   : "lz4 frame holds " + std::to_string(info.contentSize) +
                         " bytes, chunk header says " + std::to_string(uncompressed_size);
      LZ4F_freeDecompressionContext(ctx);
      return false;
    }
    in_pos = header_n;
    out->assign(static_cast<std::size_t>(uncompressed_size), 0);
    while (hint != 0 && in_pos < size) {
      std::size_t in_n = size - in_pos;
      std::size_t out_n = out->size() - out_pos;
      hint = LZ4F_decompress(ctx, out->data() + out_pos, &out_n, data + in_pos, &in_n, nullptr);
      if (LZ4F_isError(hint)) {
        *error = std::string("lz4: ") + LZ4F_getErrorName(hint);
        LZ4F_freeDecompressionContext(ctx);
        return false;
      }
      if (in_n == 0 && out_n == 0) break;  // no progress: output full or input exhausted
      in_pos += in_n;
      out_pos += out_n;
    }
    LZ4F_freeDecompressionContext(ctx);
    if (hint != 0 || out_pos != uncompressed_size) {
      *error = "lz4 chunk incomplete or of the wrong size (" + std::to_string(out_pos) +
               " bytes, header says " + std::to_string(uncompressed_size) + ")";
      return false;
    }
    return true;
  }
  *error = "unsupported compression '" + compression + "'";
  return false;
}

}  // namespace detail
}  // namespace imp::mcap
