// MCAP reader: loads a file, validates every record, then iterates over its messages.

#include "imp/mcap/reader.h"

#include <cstring>

#include "compression.h"
#include "format.h"
#include "imp/error.h"
#include "imp/regular_file.h"

namespace imp::mcap {

using detail::Cursor;

void Reader::Load(const std::string& path) {
  path_ = path;
  file_ = ReadRegularFileBytes(path, kMaxFileBytes);
  CheckMagic();
}

void Reader::CheckMagic() {
  if (file_.size() < 8 || std::memcmp(file_.data(), detail::kMagic, 8) != 0) {
    throw Error(path_ + ": offset 0: not an MCAP file (magic missing)");
  }
}

Reader Reader::FromBytes(std::vector<std::uint8_t> bytes, const std::string& name, Mode mode) {
  Reader reader;
  reader.path_ = name;
  reader.file_ = std::move(bytes);
  reader.CheckMagic();
  reader.Scan(mode);
  return reader;
}

Reader::Reader(const std::string& path) {
  Load(path);
  Scan(Mode::kStrict);
}

Reader Reader::Salvage(const std::string& path) {
  Reader reader;
  reader.Load(path);
  reader.Scan(Mode::kSalvage);
  return reader;
}

void Reader::OnSchema(const std::uint8_t* p, std::size_t n, std::size_t at) {
  Cursor c(p, n, at, path_);
  Schema s;
  s.id = c.U16("schema id");
  s.name = c.String("schema name");
  s.encoding = c.String("schema encoding");
  const std::uint32_t size = c.U32("schema data length");
  const std::uint8_t* data = c.Take(size, "schema data");
  s.data.assign(reinterpret_cast<const char*>(data), size);
  if (s.id == 0) c.Fail("schema id 0 is reserved");
  schemas_[s.id] = s;
}

void Reader::OnChannel(const std::uint8_t* p, std::size_t n, std::size_t at) {
  Cursor c(p, n, at, path_);
  Channel ch;
  ch.id = c.U16("channel id");
  ch.schema_id = c.U16("channel schema id");
  ch.topic = c.String("channel topic");
  ch.message_encoding = c.String("channel message encoding");
  ch.metadata = c.Map("channel metadata");
  if (ch.schema_id != 0) {
    auto it = schemas_.find(ch.schema_id);
    if (it == schemas_.end()) {
      c.Fail("channel '" + ch.topic + "' refers to unknown schema " + std::to_string(ch.schema_id));
    }
    ch.schema_name = it->second.name;
  }
  channels_[ch.id] = ch;
}

void Reader::OnMetadata(const std::uint8_t* p, std::size_t n, std::size_t at) {
  Cursor c(p, n, at, path_);
  std::string name = c.String("metadata name");
  metadata_.emplace_back(name, c.Map("metadata"));
}

// Walks the records of buffer `buffer` (-1: the file from `record_offset`; else a decompressed
// chunk; offsets are then reported within the chunk) and stops at the end of the data section
// (file) or of the buffer (chunk).
void Reader::ScanRecords(int buffer, std::size_t record_offset, bool in_chunk) {
  const std::size_t size = buffer < 0 ? file_.size() : chunks_[buffer].size();
  std::size_t pos = record_offset;
  bool first = !in_chunk;
  while (pos < size) {
    pos = ScanRecord(buffer, pos, in_chunk, first, true);
    if (pos == kDataEnded) return;
    first = false;
  }
  if (!in_chunk) {
    Cursor end(file_.data() + pos, 0, pos, path_);
    end.Fail("file ends without data end and footer (truncated)");
  }
}

std::size_t Reader::ScanRecord(int buffer, std::size_t pos, bool in_chunk, bool first,
                               bool summary) {
  const std::vector<std::uint8_t>& bytes = buffer < 0 ? file_ : chunks_[buffer];
  Cursor head(bytes.data() + pos, bytes.size() - pos, pos, path_);
  const std::uint8_t opcode = head.U8("record opcode");
  const std::uint64_t length = head.U64("record length");
  const std::size_t content = pos + detail::kRecordPrefix;
  const std::uint8_t* p = head.Take(length, "record");
  const std::size_t n = static_cast<std::size_t>(length);
  if (first && opcode != detail::kHeader) head.Fail("first record is not a header");
  used_end_ = content + n;
  switch (opcode) {
    case detail::kHeader: {
      Cursor c(p, n, content, path_);
      c.String("header profile");
      c.String("header library");
      break;
    }
    case detail::kSchema:
      OnSchema(p, n, content);
      break;
    case detail::kChannel:
      OnChannel(p, n, content);
      break;
    case detail::kMessage: {
      Cursor c(p, n, content, path_);
      const std::uint16_t channel = c.U16("message channel id");
      c.U32("message sequence");
      c.U64("message log time");
      c.U64("message publish time");
      if (channels_.count(channel) == 0) {
        c.Fail("message on unknown channel " + std::to_string(channel));
      }
      messages_.push_back({buffer, content, n});
      break;
    }
    case detail::kChunk:
      if (in_chunk) head.Fail("chunk inside a chunk");
      used_end_ = ScanChunk(pos, content, n);
      return content + n;
    case detail::kMetadata:
      OnMetadata(p, n, content);
      break;
    case detail::kDataEnd: {
      if (in_chunk) head.Fail("data end inside a chunk");
      if (!summary) return kDataEnded;
      Cursor c(p, n, content, path_);
      const std::uint32_t crc = c.U32("data section crc");
      if (crc != 0 && crc != detail::Crc32(0, file_.data(), pos)) {
        head.Fail("data section CRC mismatch");
      }
      ScanSummary(content + n);
      return kDataEnded;
    }
    case detail::kFooter:
      if (in_chunk) head.Fail("footer inside a chunk");
      if (summary) ScanSummary(pos);
      return kDataEnded;
    default:
      break;  // message indexes, attachments, unknown records: skipped
  }
  return content + n;
}

void Reader::SalvageRecords() {
  std::size_t pos = 8;
  // Where the bytes of the last intact record end: a damaged length can frame a chunk intact yet
  // claim more bytes than it uses, and the search for the next chunk must not skip those.
  std::size_t resume = pos;
  bool first = true;
  while (pos < file_.size()) {
    try {
      pos = ScanRecord(-1, pos, false, first, false);
      if (pos == kDataEnded) return;  // the summary is not needed: Recover rebuilds it
      resume = used_end_;
    } catch (const Error& e) {
      const std::size_t bad = pos;
      pos = NextIntactChunk(resume < pos ? resume : pos + 1);
      resume = pos;
      damage_.push_back(std::string(e.what()) +
                        (pos == kDataEnded ? "; no intact chunk after offset " + std::to_string(bad)
                                           : "; resumed after the intact chunk ending at offset " +
                                                 std::to_string(pos)));
      if (pos == kDataEnded) return;
    }
    first = false;
  }
  damage_.push_back(path_ + ": offset " + std::to_string(pos) +
                    ": file ends without data end and footer (truncated)");
}

std::size_t Reader::NextIntactChunk(std::size_t from) {
  // Smallest chunk content: times, sizes, CRC and an empty compression string.
  constexpr std::size_t kMinChunk = 8 + 8 + 8 + 4 + 4 + 8;
  for (std::size_t at = from; at + detail::kRecordPrefix + kMinChunk <= file_.size(); ++at) {
    if (file_[at] != detail::kChunk) continue;
    Cursor head(file_.data() + at + 1, file_.size() - at - 1, at + 1, path_);
    const std::uint64_t length = head.U64("record length");
    if (length < kMinChunk || length > head.remaining()) continue;
    // A candidate must carry a CRC (every chunk this writer makes does): bytes that merely look
    // like a chunk header inside damaged data are then all but certain to be refused.
    Cursor fields(file_.data() + at + detail::kRecordPrefix, kMinChunk, 0, path_);
    fields.Take(24, "chunk times and size");
    if (fields.U32("chunk crc") == 0) continue;
    try {
      return ScanChunk(at, at + detail::kRecordPrefix, static_cast<std::size_t>(length));
    } catch (const Error&) {
      // not an intact chunk: keep looking
    }
  }
  return kDataEnded;
}

std::size_t Reader::ScanChunk(std::size_t record_offset, std::size_t content, std::size_t length) {
  Cursor c(file_.data() + content, length, content, path_);
  c.U64("chunk start time");
  c.U64("chunk end time");
  const std::uint64_t uncompressed_size = c.U64("chunk uncompressed size");
  const std::uint32_t crc = c.U32("chunk crc");
  const std::string compression = c.String("chunk compression");
  const std::uint64_t size = c.U64("chunk records length");
  const std::size_t data_offset = c.offset();
  const std::uint8_t* data = c.Take(size, "chunk records");
  std::vector<std::uint8_t> records;
  std::string error;
  if (!detail::Decompress(compression, data, static_cast<std::size_t>(size), uncompressed_size,
                          &records, &error)) {
    throw Error(path_ + ": offset " + std::to_string(data_offset) + ": chunk at " +
                std::to_string(record_offset) + ": " + error);
  }
  if (crc != 0 && crc != detail::Crc32(0, records.data(), records.size())) {
    throw Error(path_ + ": offset " + std::to_string(record_offset) + ": chunk CRC mismatch");
  }
  chunks_.push_back(std::move(records));
  const std::size_t messages_before = messages_.size();
  try {
    ScanRecords(static_cast<int>(chunks_.size() - 1), 0, true);
  } catch (const Error& e) {
    messages_.resize(messages_before);
    chunks_.pop_back();
    throw Error(std::string(e.what()) + " (inside the chunk at offset " +
                std::to_string(record_offset) + ")");
  }
  ++chunk_count_;
  return data_offset + static_cast<std::size_t>(size);
}

void Reader::ScanSummary(std::size_t start) {
  // Summary and summary offset records, then the footer and the closing magic.
  std::size_t pos = start;
  while (true) {
    Cursor head(file_.data() + pos, file_.size() - pos, pos, path_);
    const std::uint8_t opcode = head.U8("record opcode");
    const std::uint64_t length = head.U64("record length");
    const std::uint8_t* p = head.Take(length, "record");
    if (opcode == detail::kFooter) {
      Cursor c(p, static_cast<std::size_t>(length), pos + detail::kRecordPrefix, path_);
      const std::uint64_t summary_start = c.U64("footer summary start");
      c.U64("footer summary offset start");
      const std::size_t crc_at = c.offset();
      const std::uint32_t crc = c.U32("footer summary crc");
      if (summary_start != 0 && crc != 0) {
        if (summary_start > crc_at ||
            crc != detail::Crc32(0, file_.data() + summary_start, crc_at - summary_start)) {
          c.Fail("summary CRC mismatch");
        }
      }
      const std::size_t end = pos + detail::kRecordPrefix + static_cast<std::size_t>(length);
      if (file_.size() - end != 8 || std::memcmp(file_.data() + end, detail::kMagic, 8) != 0) {
        Cursor tail(file_.data() + end, 0, end, path_);
        tail.Fail("closing magic missing after the footer");
      }
      finalised_ = true;
      return;
    }
    pos += detail::kRecordPrefix + static_cast<std::size_t>(length);
  }
}

void Reader::Scan(Mode mode) {
  if (mode == Mode::kStrict) {
    ScanRecords(-1, 8, false);
  } else {
    SalvageRecords();
  }
}

bool Reader::Next(Message* message) {
  if (next_ >= messages_.size()) return false;
  const MessageRef& ref = messages_[next_++];
  const std::vector<std::uint8_t>& bytes = ref.buffer < 0 ? file_ : chunks_[ref.buffer];
  Cursor c(bytes.data() + ref.offset, ref.length, ref.offset, path_);
  message->channel_id = c.U16("message channel id");
  message->sequence = c.U32("message sequence");
  message->log_time_ns = c.U64("message log time");
  message->publish_time_ns = c.U64("message publish time");
  const std::size_t n = c.remaining();
  const std::uint8_t* data = c.Take(n, "message data");
  message->data.assign(data, data + n);
  return true;
}

}  // namespace imp::mcap
