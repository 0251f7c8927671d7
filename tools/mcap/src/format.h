#pragma once

// MCAP wire primitives (https://mcap.dev/spec): opcodes, the magic, little-endian encoding of
// records, a bounds-checked decoder and CRC-32. Internal to imp::mcap.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace imp::mcap::detail {

/// The 8 magic bytes that open and close every MCAP file (major version '0').
inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

/// Record opcodes of the spec.
enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// Bytes of a record's opcode and content length prefix.
inline constexpr std::size_t kRecordPrefix = 9;

/// CRC-32 (IEEE, as zlib) of `size` bytes, continuing from `crc` (0 to start).
std::uint32_t Crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t size);

/// Appends little-endian primitives, strings (uint32 length prefix) and string maps.
class Encoder {
 public:
  void U8(std::uint8_t v) { bytes_.push_back(v); }
  void U16(std::uint16_t v) { Le(v, 2); }
  void U32(std::uint32_t v) { Le(v, 4); }
  void U64(std::uint64_t v) { Le(v, 8); }
  void String(const std::string& s);
  void Raw(const std::uint8_t* data, std::size_t size) {
    bytes_.insert(bytes_.end(), data, data + size);
  }
  void Map(const std::map<std::string, std::string>& map);
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  void Le(std::uint64_t v, int n);
  std::vector<std::uint8_t> bytes_;
};

/// Wraps `content` as one record: opcode, uint64 content length, content.
std::vector<std::uint8_t> Record(Opcode opcode, const std::vector<std::uint8_t>& content);

/// Reads primitives from [data, data + size); any read past the end throws imp::Error naming
/// `file`, the absolute offset (base + position) and the field.
class Cursor {
 public:
  Cursor(const std::uint8_t* data, std::size_t size, std::size_t base, const std::string& file)
      : data_(data), size_(size), base_(base), file_(file) {}
  std::uint8_t U8(const char* field) { return static_cast<std::uint8_t>(Le(1, field)); }
  std::uint16_t U16(const char* field) { return static_cast<std::uint16_t>(Le(2, field)); }
  std::uint32_t U32(const char* field) { return static_cast<std::uint32_t>(Le(4, field)); }
  std::uint64_t U64(const char* field) { return Le(8, field); }
  std::string String(const char* field);
  std::map<std::string, std::string> Map(const char* field);
  /// Returns a pointer to the next `n` bytes and skips them.
  const std::uint8_t* Take(std::uint64_t n, const char* field);
  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return size_ - pos_; }
  /// Absolute offset of the current position.
  std::size_t offset() const { return base_ + pos_; }
  /// Throws imp::Error "<file>: offset <offset()>: <what>".
  [[noreturn]] void Fail(const std::string& what) const;

 private:
  std::uint64_t Le(int n, const char* field);
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t base_;
  std::size_t pos_ = 0;
  const std::string& file_;
};

}  // namespace imp::mcap::detail
