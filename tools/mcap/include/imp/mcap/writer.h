#pragma once

// MCAP writer: header, schemas, channels, chunked messages with message indexes, optional zstd or
// lz4 chunk compression, metadata, and on Close a summary (schemas, channels, statistics, chunk
// and metadata indexes, summary offsets), footer and CRCs. Optionally splits the recording into
// numbered files by size or duration; every file is complete and readable on its own.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "imp/mcap/mcap.h"

namespace imp::mcap {

/// Options of a Writer.
struct WriterOptions {
  Compression compression = Compression::kNone;
  int zstd_level = 1;                     ///< 1 (fast) .. 19 (small)
  std::uint64_t chunk_size = 256 * 1024;  ///< uncompressed bytes after which a chunk is closed
  std::uint64_t split_size_bytes = 0;     ///< start a new file beyond this size; 0: never
  std::uint64_t split_duration_ns = 0;    ///< new file after this much log time; 0: never
  std::string profile;                    ///< header profile (empty: none)
  std::string library = "imp_mcap";       ///< header library
};

/// Writes one recording. Not thread-safe: call it from one thread. Each completed chunk is
/// flushed to the file at once, so a killed writer leaves every complete chunk recoverable.
class Writer {
 public:
  /// Opens `path` (or, when splitting, <stem>_000<ext>, <stem>_001<ext>, ...) and writes the
  /// header. Throws imp::Error naming the file if it cannot be created.
  Writer(const std::string& path, WriterOptions options);
  /// Closes the recording (as Close), reporting an error on stderr instead of throwing.
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Adds a schema; returns its id (1, 2, ...).
  std::uint16_t AddSchema(const std::string& name, const std::string& encoding,
                          const std::string& data);
  /// Adds a channel on `schema_id` (0: none); returns its id (0, 1, ...). Throws imp::Error on an
  /// unknown schema id.
  std::uint16_t AddChannel(std::uint16_t schema_id, const std::string& topic,
                           const std::string& message_encoding,
                           const std::map<std::string, std::string>& metadata);
  /// Appends one message; throws imp::Error on an unknown channel or an I/O error.
  void Write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size);
  /// Appends `message`.
  void Write(const Message& message);
  /// Writes a metadata record into the current file (it is indexed in that file's summary).
  void AddMetadata(const std::string& name, const std::map<std::string, std::string>& values);
  /// Closes the open chunk (if any) and flushes it to disk.
  void Flush();
  /// Finishes the current file: last chunk, data end, summary, footer, magic. Idempotent.
  void Close();

  /// Every file written so far, in order.
  const std::vector<std::string>& paths() const { return paths_; }
  /// Bytes written to all files so far (chunks still in memory are not counted).
  std::uint64_t bytes_written() const { return bytes_before_ + offset_; }
  /// Messages written so far (all files).
  std::uint64_t message_count() const { return total_messages_; }

 private:
  struct ChunkIndex;
  void OpenFile();
  void FinishFile();
  void CloseChunk();
  void MaybeSplit(std::uint64_t log_time_ns);
  void WriteRaw(const std::vector<std::uint8_t>& bytes);
  void WriteSchemaAndChannelRecords();

  std::string path_;
  WriterOptions options_;
  std::vector<std::string> paths_;
  std::FILE* file_ = nullptr;
  bool closed_ = false;
  std::uint64_t offset_ = 0;        // bytes in the current file
  std::uint64_t bytes_before_ = 0;  // bytes in finished files
  std::uint32_t data_crc_ = 0;
  std::uint64_t total_messages_ = 0;

  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;

  // Open chunk.
  std::vector<std::uint8_t> chunk_;
  std::uint64_t chunk_start_ns_ = 0;
  std::uint64_t chunk_end_ns_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;

  // Per file, for the summary.
  std::vector<std::unique_ptr<ChunkIndex>> chunk_indexes_;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> metadata_offsets_;  // offset, length
  std::vector<std::string> metadata_names_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t file_messages_ = 0;
  std::uint64_t file_start_ns_ = 0;
  std::uint64_t file_end_ns_ = 0;
};

}  // namespace imp::mcap
