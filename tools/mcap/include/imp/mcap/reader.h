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

/// Largest recording a Reader opens: it holds the whole file in memory (a one-hour wall run
/// records about 1.2 GB; imp_record --split-size keeps files smaller).
inline constexpr std::uint64_t kMaxFileBytes = std::uint64_t{4} << 30;

/// Reads one MCAP file into memory and iterates over its messages.
class Reader {
 public:
  /// How a file is scanned: kStrict refuses any flaw; kSalvage keeps every intact record.
  enum class Mode { kStrict, kSalvage };

  /// Opens and validates `path`; throws imp::Error naming the file and offset if it is not a
  /// complete, valid MCAP file, or naming the file if it is not a regular file of at most
  /// kMaxFileBytes.
  explicit Reader(const std::string& path);

  /// Opens every intact record of a possibly cut or damaged file: a record that fails (a chunk's
  /// CRC, its decompression, a record running past the end) is skipped and the scan resumes at
  /// the next intact chunk record, found byte by byte; the scan ends at the data end record (the
  /// summary is not needed). Never throws on content (only if the file cannot be read or does
  /// not start with the MCAP magic); damage() says what was skipped.
  static Reader Salvage(const std::string& path);

  /// Reads a file's bytes already in memory; `name` stands for the file in errors.
  static Reader FromBytes(std::vector<std::uint8_t> bytes, const std::string& name,
                          Mode mode = Mode::kStrict);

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
  /// Number of messages in the file (or its intact records).
  std::size_t message_count() const { return messages_.size(); }
  /// Number of complete chunks read.
  std::size_t chunk_count() const { return chunk_count_; }
  /// Whether the file had a summary section and footer (a finalised file).
  bool finalised() const { return finalised_; }
  /// kSalvage only: each damaged region skipped, in file order, and a truncation at the end
  /// (empty if the data section was complete).
  const std::vector<std::string>& damage() const { return damage_; }

 private:
  struct MessageRef {
    int buffer;  // -1: the file, else index into chunks_
    std::size_t offset;
    std::size_t length;
  };
  /// ScanRecord's result when the data section ended (data end or footer record).
  static constexpr std::size_t kDataEnded = static_cast<std::size_t>(-1);
  Reader() = default;
  void Load(const std::string& path);
  void CheckMagic();
  void Scan(Mode mode);
  /// Scans a chunk record's content; returns where the bytes it uses end (its records' end).
  std::size_t ScanChunk(std::size_t record_offset, std::size_t content, std::size_t length);
  void ScanRecords(int buffer, std::size_t record_offset, bool in_chunk);
  /// Scans the record at `pos` of `buffer`; returns the offset after it or kDataEnded. With
  /// `summary` the summary section after a data end is validated too.
  std::size_t ScanRecord(int buffer, std::size_t pos, bool in_chunk, bool first, bool summary);
  void SalvageRecords();
  /// Scans the first intact chunk record at or after `from`; returns where its bytes end, or
  /// kDataEnded if there is none.
  std::size_t NextIntactChunk(std::size_t from);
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
  std::vector<std::string> damage_;
  std::size_t used_end_ = 0;  // where the bytes of the record ScanRecord last read end
};

/// Summary of a recovery.
struct RecoverResult {
  std::size_t messages = 0;         ///< messages written to the output
  std::size_t chunks = 0;           ///< intact chunks found in the input
  std::vector<std::string> damage;  ///< what was skipped (empty: the input was complete)
};

/// Copies every schema, channel, metadata record and message of the intact records of `in` (a
/// file cut by SIGKILL, or with damaged chunks; Reader::Salvage) into a new, finalised file
/// `out` compressed with `compression`, whose summary is rebuilt from what was kept. Throws
/// imp::Error if `in` cannot be read or `out` cannot be written.
RecoverResult Recover(const std::string& in, const std::string& out, Compression compression);
/// As Recover, from a Reader opened with Reader::Salvage (or FromBytes in kSalvage); `source`
/// names the input in the output's metadata.
RecoverResult Recover(Reader& reader, const std::string& source, const std::string& out,
                      Compression compression);

}  // namespace imp::mcap
