// MCAP wire primitives: encoding, bounds-checked decoding, CRC-32.

#include "format.h"

#include <zlib.h>

#include "imp/error.h"

namespace imp::mcap::detail {

std::uint32_t Crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  // zlib's crc32 takes uInt lengths; feed large buffers in pieces.
  while (size > 0) {
    const std::size_t n = size > (1u << 30) ? (1u << 30) : size;
    crc = static_cast<std::uint32_t>(::crc32(crc, data, static_cast<uInt>(n)));
    data += n;
    size -= n;
  }
  return crc;
}

void Encoder::Le(std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void Encoder::String(const std::string& s) {
  U32(static_cast<std::uint32_t>(s.size()));
  Raw(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
}

void Encoder::Map(const std::map<std::string, std::string>& map) {
  Encoder entries;
  for (const auto& [key, value] : map) {
    entries.String(key);
    entries.String(value);
  }
  U32(static_cast<std::uint32_t>(entries.bytes().size()));
  Raw(entries.bytes().data(), entries.bytes().size());
}

std::vector<std::uint8_t> Record(Opcode opcode, const std::vector<std::uint8_t>& content) {
  Encoder e;
  e.U8(opcode);
  e.U64(content.size());
  e.Raw(content.data(), content.size());
  return std::move(e.bytes());
}

void Cursor::Fail(const std::string& what) const {
  throw Error(file_ + ": offset " + std::to_string(offset()) + ": " + what);
}

std::uint64_t Cursor::Le(int n, const char* field) {
  if (remaining() < static_cast<std::size_t>(n)) Fail(std::string("truncated ") + field);
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(data_[pos_ + i]) << (8 * i);
  pos_ += static_cast<std::size_t>(n);
  return v;
}

const std::uint8_t* Cursor::Take(std::uint64_t n, const char* field) {
  if (n > remaining()) {
    Fail(std::string(field) + " length " + std::to_string(n) + " exceeds the " +
         std::to_string(remaining()) + " bytes left");
  }
  const std::uint8_t* p = data_ + pos_;
  pos_ += static_cast<std::size_t>(n);
  return p;
}

std::string Cursor::String(const char* field) {
  const std::uint32_t n = U32(field);
  const std::uint8_t* p = Take(n, field);
  return std::string(reinterpret_cast<const char*>(p), n);
}

std::map<std::string, std::string> Cursor::Map(const char* field) {
  const std::uint32_t n = U32(field);
  const std::size_t start = offset();
  Cursor entries(Take(n, field), n, start, file_);
  std::map<std::string, std::string> map;
  while (entries.remaining() > 0) {
    std::string key = entries.String(field);
    map[key] = entries.String(field);
  }
  return map;
}

}  // namespace imp::mcap::detail
