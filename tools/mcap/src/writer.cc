// MCAP writer: data section with chunks and message indexes, summary, footer (mcap.dev/spec).

#include "imp/mcap/writer.h"

#include <cerrno>
#include <cstring>
#include <iostream>

#include "compression.h"
#include "format.h"
#include "imp/error.h"

namespace imp::mcap {

using detail::Encoder;
using detail::Record;

/// Summary entry of one written chunk.
struct Writer::ChunkIndex {
  std::uint64_t start_ns = 0;
  std::uint64_t end_ns = 0;
  std::uint64_t chunk_offset = 0;
  std::uint64_t chunk_length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

namespace {

/// <stem>_<NNN><ext> for split recordings ("run.mcap" -> "run_002.mcap").
std::string NumberedPath(const std::string& path, std::size_t index) {
  const std::size_t slash = path.find_last_of('/');
  std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) dot = path.size();
  char number[16];
  std::snprintf(number, sizeof number, "_%03zu", index);
  return path.substr(0, dot) + number + path.substr(dot);
}

std::vector<std::uint8_t> SchemaContent(const Schema& s) {
  Encoder e;
  e.U16(s.id);
  e.String(s.name);
  e.String(s.encoding);
  e.U32(static_cast<std::uint32_t>(s.data.size()));
  e.Raw(reinterpret_cast<const std::uint8_t*>(s.data.data()), s.data.size());
  return std::move(e.bytes());
}

std::vector<std::uint8_t> ChannelContent(const Channel& c) {
  Encoder e;
  e.U16(c.id);
  e.U16(c.schema_id);
  e.String(c.topic);
  e.String(c.message_encoding);
  e.Map(c.metadata);
  return std::move(e.bytes());
}

}  // namespace

Writer::Writer(const std::string& path, WriterOptions options)
    : path_(path), options_(std::move(options)) {
  if (options_.chunk_size == 0) throw Error("mcap writer: chunk_size must be positive");
  OpenFile();
}

Writer::~Writer() {
  try {
    Close();
  } catch (const std::exception& e) {
    std::cerr << "mcap writer: " << e.what() << "\n";
  }
}

void Writer::WriteRaw(const std::vector<std::uint8_t>& bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw Error(paths_.back() + ": write failed: " + std::strerror(errno));
  }
  data_crc_ = detail::Crc32(data_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

void Writer::OpenFile() {
  const bool split = options_.split_size_bytes > 0 || options_.split_duration_ns > 0;
  const std::string path = split ? NumberedPath(path_, paths_.size()) : path_;
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw Error(path + ": cannot create: " + std::strerror(errno));
  paths_.push_back(path);
  offset_ = 0;
  data_crc_ = 0;
  chunk_indexes_.clear();
  metadata_offsets_.clear();
  metadata_names_.clear();
  channel_counts_.clear();
  file_messages_ = 0;
  file_start_ns_ = 0;
  file_end_ns_ = 0;
  WriteRaw(std::vector<std::uint8_t>(detail::kMagic, detail::kMagic + 8));
  Encoder header;
  header.String(options_.profile);
  header.String(options_.library);
  WriteRaw(Record(detail::kHeader, header.bytes()));
  WriteSchemaAndChannelRecords();
  std::fflush(file_);
}

void Writer::WriteSchemaAndChannelRecords() {
  for (const Schema& s : schemas_) WriteRaw(Record(detail::kSchema, SchemaContent(s)));
  for (const Channel& c : channels_) WriteRaw(Record(detail::kChannel, ChannelContent(c)));
}

std::uint16_t Writer::AddSchema(const std::string& name, const std::string& encoding,
                                const std::string& data) {
  Schema s;
  s.id = static_cast<std::uint16_t>(schemas_.size() + 1);
  s.name = name;
  s.encoding = encoding;
  s.data = data;
  CloseChunk();  // a schema precedes, outside any chunk, every message that uses it
  WriteRaw(Record(detail::kSchema, SchemaContent(s)));
  schemas_.push_back(s);
  return s.id;
}

std::uint16_t Writer::AddChannel(std::uint16_t schema_id, const std::string& topic,
                                 const std::string& message_encoding,
                                 const std::map<std::string, std::string>& metadata) {
  if (schema_id > schemas_.size()) {
    throw Error("mcap writer: channel '" + topic + "' names unknown schema id " +
                std::to_string(schema_id));
  }
  Channel c;
  c.id = static_cast<std::uint16_t>(channels_.size());
  c.schema_id = schema_id;
  c.topic = topic;
  c.message_encoding = message_encoding;
  c.metadata = metadata;
  if (schema_id > 0) c.schema_name = schemas_[schema_id - 1].name;
  CloseChunk();
  WriteRaw(Record(detail::kChannel, ChannelContent(c)));
  channels_.push_back(c);
  return c.id;
}

void Writer::MaybeSplit(std::uint64_t log_time_ns) {
  const bool by_size =
      options_.split_size_bytes > 0 && offset_ + chunk_.size() >= options_.split_size_bytes;
  const bool by_time = options_.split_duration_ns > 0 && file_messages_ > 0 &&
                       log_time_ns >= file_start_ns_ &&
                       log_time_ns - file_start_ns_ >= options_.split_duration_ns;
  if (!by_size && !by_time) return;
  if (file_messages_ == 0) return;  // never leave a file without messages
  FinishFile();
  OpenFile();
}

void Writer::Write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                   std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size) {
  if (closed_) throw Error("mcap writer: Write after Close");
  if (channel_id >= channels_.size()) {
    throw Error("mcap writer: unknown channel id " + std::to_string(channel_id));
  }
  MaybeSplit(log_time_ns);
  if (chunk_.empty() || log_time_ns < chunk_start_ns_) chunk_start_ns_ = log_time_ns;
  if (chunk_.empty() || log_time_ns > chunk_end_ns_) chunk_end_ns_ = log_time_ns;
  if (file_messages_ == 0 || log_time_ns < file_start_ns_) file_start_ns_ = log_time_ns;
  if (file_messages_ == 0 || log_time_ns > file_end_ns_) file_end_ns_ = log_time_ns;
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  Encoder e;
  e.U8(detail::kMessage);
  e.U64(2 + 4 + 8 + 8 + size);
  e.U16(channel_id);
  e.U32(sequence);
  e.U64(log_time_ns);
  e.U64(publish_time_ns);
  chunk_.insert(chunk_.end(), e.bytes().begin(), e.bytes().end());
  chunk_.insert(chunk_.end(), data, data + size);
  ++channel_counts_[channel_id];
  ++file_messages_;
  ++total_messages_;
  if (chunk_.size() >= options_.chunk_size) CloseChunk();
}

void Writer::Write(const Message& m) {
  Write(m.channel_id, m.sequence, m.log_time_ns, m.publish_time_ns, m.data.data(), m.data.size());
}

void Writer::CloseChunk() {
  if (chunk_.empty()) return;
  const std::vector<std::uint8_t> compressed =
      detail::Compress(options_.compression, options_.zstd_level, chunk_);
  auto index = std::make_unique<ChunkIndex>();
  index->start_ns = chunk_start_ns_;
  index->end_ns = chunk_end_ns_;
  index->chunk_offset = offset_;
  index->compressed_size = compressed.size();
  index->uncompressed_size = chunk_.size();
  Encoder e;
  e.U64(chunk_start_ns_);
  e.U64(chunk_end_ns_);
  e.U64(chunk_.size());
  e.U32(detail::Crc32(0, chunk_.data(), chunk_.size()));
  e.String(std::string(ToString(options_.compression)));
  e.U64(compressed.size());
  e.Raw(compressed.data(), compressed.size());
  const std::vector<std::uint8_t> record = Record(detail::kChunk, e.bytes());
  index->chunk_length = record.size();
  WriteRaw(record);
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    Encoder m;
    m.U16(channel);
    m.U32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) {
      m.U64(time);
      m.U64(offset);
    }
    index->message_index_offsets[channel] = offset_;
    WriteRaw(Record(detail::kMessageIndex, m.bytes()));
  }
  index->message_index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(std::move(index));
  chunk_.clear();
  chunk_index_.clear();
  std::fflush(file_);
}

void Writer::Flush() {
  if (closed_) return;
  CloseChunk();
  std::fflush(file_);
}

void Writer::AddMetadata(const std::string& name,
                         const std::map<std::string, std::string>& values) {
  if (closed_) throw Error("mcap writer: AddMetadata after Close");
  CloseChunk();
  Encoder e;
  e.String(name);
  e.Map(values);
  const std::vector<std::uint8_t> record = Record(detail::kMetadata, e.bytes());
  metadata_offsets_.emplace_back(offset_, record.size());
  metadata_names_.push_back(name);
  WriteRaw(record);
  std::fflush(file_);
}

void Writer::FinishFile() {
  CloseChunk();
  Encoder end;
  end.U32(data_crc_);
  WriteRaw(Record(detail::kDataEnd, end.bytes()));

  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0;
  std::vector<std::uint8_t> summary;
  struct Group {
    detail::Opcode opcode;
    std::uint64_t start;
    std::uint64_t length;
  };
  std::vector<Group> groups;
  auto append = [&](detail::Opcode opcode, const std::vector<std::uint8_t>& content) {
    if (groups.empty() || groups.back().opcode != opcode) {
      groups.push_back({opcode, summary_start + summary.size(), 0});
    }
    const std::vector<std::uint8_t> record = Record(opcode, content);
    summary.insert(summary.end(), record.begin(), record.end());
    groups.back().length += record.size();
  };
  for (const Schema& s : schemas_) append(detail::kSchema, SchemaContent(s));
  for (const Channel& c : channels_) append(detail::kChannel, ChannelContent(c));
  {
    Encoder st;
    st.U64(file_messages_);
    st.U16(static_cast<std::uint16_t>(schemas_.size()));
    st.U32(static_cast<std::uint32_t>(channels_.size()));
    st.U32(0);  // attachments
    st.U32(static_cast<std::uint32_t>(metadata_offsets_.size()));
    st.U32(static_cast<std::uint32_t>(chunk_indexes_.size()));
    st.U64(file_start_ns_);
    st.U64(file_end_ns_);
    Encoder counts;
    for (const auto& [channel, count] : channel_counts_) {
      counts.U16(channel);
      counts.U64(count);
    }
    st.U32(static_cast<std::uint32_t>(counts.bytes().size()));
    st.Raw(counts.bytes().data(), counts.bytes().size());
    append(detail::kStatistics, st.bytes());
  }
  for (const auto& ci : chunk_indexes_) {
    Encoder e;
    e.U64(ci->start_ns);
    e.U64(ci->end_ns);
    e.U64(ci->chunk_offset);
    e.U64(ci->chunk_length);
    Encoder offsets;
    for (const auto& [channel, offset] : ci->message_index_offsets) {
      offsets.U16(channel);
      offsets.U64(offset);
    }
    e.U32(static_cast<std::uint32_t>(offsets.bytes().size()));
    e.Raw(offsets.bytes().data(), offsets.bytes().size());
    e.U64(ci->message_index_length);
    e.String(std::string(ToString(options_.compression)));
    e.U64(ci->compressed_size);
    e.U64(ci->uncompressed_size);
    append(detail::kChunkIndex, e.bytes());
  }
  for (std::size_t i = 0; i < metadata_offsets_.size(); ++i) {
    Encoder e;
    e.U64(metadata_offsets_[i].first);
    e.U64(metadata_offsets_[i].second);
    e.String(metadata_names_[i]);
    append(detail::kMetadataIndex, e.bytes());
  }
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const Group& g : groups) {
    Encoder e;
    e.U8(g.opcode);
    e.U64(g.start);
    e.U64(g.length);
    const std::vector<std::uint8_t> record = Record(detail::kSummaryOffset, e.bytes());
    summary.insert(summary.end(), record.begin(), record.end());
  }
  // Footer; its CRC covers the summary and summary offset sections and the footer up to the CRC.
  Encoder footer;
  footer.U8(detail::kFooter);
  footer.U64(8 + 8 + 4);
  footer.U64(summary_start);
  footer.U64(summary_offset_start);
  summary.insert(summary.end(), footer.bytes().begin(), footer.bytes().end());
  summary_crc = detail::Crc32(0, summary.data(), summary.size());
  Encoder crc;
  crc.U32(summary_crc);
  summary.insert(summary.end(), crc.bytes().begin(), crc.bytes().end());
  summary.insert(summary.end(), detail::kMagic, detail::kMagic + 8);
  WriteRaw(summary);
  if (std::fclose(file_) != 0) {
    file_ = nullptr;
    throw Error(paths_.back() + ": close failed: " + std::strerror(errno));
  }
  file_ = nullptr;
  bytes_before_ += offset_;
  offset_ = 0;
}

void Writer::Close() {
  if (closed_) return;
  closed_ = true;
  FinishFile();
}

}  // namespace imp::mcap
