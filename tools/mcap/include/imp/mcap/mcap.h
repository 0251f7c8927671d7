#pragma once

// Plain types of the MCAP container format (https://mcap.dev/spec, major version 0) shared by
// the writer and the reader of imp::mcap. Times are nanoseconds since an arbitrary epoch (the
// recorder uses the system clock, Unix epoch).

#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace imp::mcap {

/// Chunk compression: none, Zstandard ("zstd") or LZ4 frame format ("lz4").
enum class Compression { kNone, kZstd, kLz4 };

/// The MCAP compression string: "", "zstd" or "lz4".
std::string_view ToString(Compression compression);

/// Parses "none" (or ""), "zstd" or "lz4"; throws imp::Error naming the value otherwise.
Compression ParseCompression(std::string_view name);

/// A schema record: name (IDL type name), encoding ("omgidl") and data (IDL text).
struct Schema {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
};

/// A channel: one topic with its message encoding, the name of its schema and free metadata.
struct Channel {
  std::uint16_t id = 0;
  std::string topic;
  std::string message_encoding;
  std::string schema_name;
  std::map<std::string, std::string> metadata;
  std::uint16_t schema_id = 0;  ///< 0: no schema
};

/// One message: channel, per-channel sequence, log time (receive) and publish time [ns], payload.
struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::vector<std::uint8_t> data;
};

/// A metadata record: a name and string key/value pairs.
using MetadataRecord = std::pair<std::string, std::map<std::string, std::string>>;

/// The "schema_version" of imp_record's "recording" metadata record (contract::kSchemaVersion
/// when written; 1 for recordings older than the key, and for files of other writers).
inline int RecordingSchemaVersion(const std::vector<MetadataRecord>& metadata) {
  for (const auto& [name, entries] : metadata) {
    const auto v = entries.find("schema_version");
    if (name == "recording" && v != entries.end()) return std::atoi(v->second.c_str());
  }
  return 1;
}

}  // namespace imp::mcap
