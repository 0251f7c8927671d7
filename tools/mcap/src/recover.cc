// Recovery of a cut or damaged recording: re-writes its intact records as a finalised file.

#include <map>

#include "imp/mcap/reader.h"
#include "imp/mcap/writer.h"

namespace imp::mcap {

RecoverResult Recover(const std::string& in, const std::string& out, Compression compression) {
  Reader reader = Reader::Salvage(in);
  return Recover(reader, in, out, compression);
}

RecoverResult Recover(Reader& reader, const std::string& source, const std::string& out,
                      Compression compression) {
  reader.Rewind();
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
  std::map<std::string, std::string> note = {
      {"source", source},
      {"messages", std::to_string(result.messages)},
      {"damaged_regions", std::to_string(reader.damage().size())}};
  for (std::size_t i = 0; i < reader.damage().size(); ++i) {
    note["damage_" + std::to_string(i)] = reader.damage()[i];
  }
  writer.AddMetadata("imp_mcap_recover", note);
  writer.Close();
  result.chunks = reader.chunk_count();
  result.damage = reader.damage();
  return result;
}

}  // namespace imp::mcap
