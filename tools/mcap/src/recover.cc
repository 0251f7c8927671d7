// Recovery of a cut recording: re-writes the valid prefix of a file as a finalised file.

#include <map>

#include "imp/mcap/reader.h"
#include "imp/mcap/writer.h"

namespace imp::mcap {

RecoverResult Recover(const std::string& in, const std::string& out, Compression compression) {
  Reader reader = Reader::OpenPrefix(in);
  WriterOptions options;
  options.compression = compression;
  Writer writer(out, options);
  std::map<std::uint16_t, std::uint16_t> schema_ids;  // input id -> output id
  for (const auto& [id, schema] : reader.schemas()) {
    schema_ids[id] = writer.AddSchema(schema.name, schema.encoding, schema.data);
  }
  std::map<std::uint16_t, std::uint16_t> channel_ids;
  for (const auto& [id, channel] : reader.channels()) {
    const std::uint16_t schema = channel.schema_id == 0 ? 0 : schema_ids.at(channel.schema_id);
    channel_ids[id] =
        writer.AddChannel(schema, channel.topic, channel.message_encoding, channel.metadata);
  }
  RecoverResult result;
  Message message;
  while (reader.Next(&message)) {
    message.channel_id = channel_ids.at(message.channel_id);
    writer.Write(message);
    ++result.messages;
  }
  for (const auto& [name, values] : reader.metadata()) writer.AddMetadata(name, values);
  std::map<std::string, std::string> note = {{"source", in},
                                             {"messages", std::to_string(result.messages)},
                                             {"stopped_by", reader.partial_error()}};
  writer.AddMetadata("imp_mcap_recover", note);
  writer.Close();
  result.chunks = reader.chunk_count();
  result.stopped_by = reader.partial_error();
  return result;
}

}  // namespace imp::mcap
