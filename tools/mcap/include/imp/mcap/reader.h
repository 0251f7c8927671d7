#pragma once

// MCAP reader: validates the whole file on opening (structure, CRCs, decompression) and then
// yields every message in file order. Throws imp::Error naming the file and byte offset of the
// first problem; it never reads outside the file.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "imp/mcap/mcap.h"

namespace imp::mcap {

/// Reads one MCAP file into memory and iterates over its messages.
class Reader {
 public:
  /// Opens and validates `path`; throws imp::Error naming the file and offset if it is not a
  /// complete, valid MCAP file.
  explicit Reader(const std::string& path);

  /// Opens the valid prefix of a possibly truncated or corrupt file: everything before the first
  /// bad or incomplete record (a chunk counts only when complete). Never throws on content
  /// (only if the file cannot be read or does not start with the MCAP magic); partial_error()
  /// says what stopped the scan.
  static Reader OpenPrefix(const std::string& path);

  /// Reads a file's bytes already in memory; `name` stands for the file in errors. With
  /// `prefix` it behaves as OpenPrefix, otherwise as the constructor.
  static Reader FromBytes(std::vector<std::uint8_t> bytes, const std::string& name,
                          bool prefix = false);

  /// Channels by id.
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  /// Schemas by id.
  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  /// Copies the next message (file order, chunks decompressed) into `*message`; false at the end.
  bool Next(Message* message);
  /// Restarts Next() from the first message.
  void Rewind() { next_ = 0; }
  /// Metadata records in file order.
  std::vector<MetadataRecord> metadata() const { return metadata_; }
  /// Number of messages in the file (or in its valid prefix).
  std::size_t message_count() const { return messages_.size(); }
  /// Number of complete chunks read.
  std::size_t chunk_count() const { return chunk_count_; }
  /// Whether the file had a summary section and footer (a finalised file).
  bool finalised() const { return finalised_; }
  /// OpenPrefix only: why the scan stopped (empty if the file was complete).
  const std::string& partial_error() const { return partial_error_; }

 private:
  struct MessageRef {
    int buffer;  // -1: the file, else index into chunks_
    std::size_t offset;
    std::size_t length;
  };
  Reader() = default;
  void Load(const std::string& path);
  void CheckMagic();
  void Scan(bool strict);
  void ScanChunk(std::size_t record_offset, std::size_t content, std::size_t length);
  void ScanRecords(int buffer, std::size_t record_offset, bool in_chunk);
  void OnSchema(const std::uint8_t* p, std::size_t n, std::size_t at);
  void OnChannel(const std::uint8_t* p, std::size_t n, std::size_t at);
  void OnMetadata(const std::uint8_t* p, std::size_t n, std::size_t at);
  void ScanSummary(std::size_t start);

  std::string path_;
  std::vector<std::uint8_t> file_;
  std::vector<std::vector<std::uint8_t>> chunks_;
  std::vector<MessageRef> messages_;
  std::map<std::uint16_t, Channel> channels_;
  std::map<std::uint16_t, Schema> schemas_;
  std::vector<MetadataRecord> metadata_;
  std::size_t chunk_count_ = 0;
  std::size_t next_ = 0;
  bool finalised_ = false;
  std::string partial_error_;
};

/// Summary of a recovery.
struct RecoverResult {
  std::size_t messages = 0;  ///< messages written to the output
  std::size_t chunks = 0;    ///< complete chunks found in the input
  std::string stopped_by;    ///< why the input's scan stopped (empty: input was complete)
};

/// Copies every schema, channel, metadata record and message of the valid prefix of `in` (a file
/// cut by SIGKILL, say) into a new, finalised file `out` compressed with `compression`. Throws
/// imp::Error if `in` cannot be read or `out` cannot be written.
RecoverResult Recover(const std::string& in, const std::string& out, Compression compression);

}  // namespace imp::mcap
