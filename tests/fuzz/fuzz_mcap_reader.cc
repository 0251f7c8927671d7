// libFuzzer harness: the MCAP reader (tools/mcap, imp::mcap::Reader) on arbitrary bytes, strict
// and salvaging.
//
// Invariants: a strict read either refuses the file with imp::Error "<name>: offset N: ..." or
// accepts it, and then every message lies on a known channel and Next() yields exactly
// message_count() messages; a salvaging read throws only when the magic is missing, never on
// content, and keeps at least every message a strict read accepted. No other exception, no
// crash, no read outside the buffer (ASan), no allocation beyond libFuzzer's RSS limit.

#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "imp/error.h"
#include "imp/mcap/reader.h"

namespace {

using imp::mcap::Reader;

/// Iterates `reader` and checks every message's channel; returns the number of messages.
std::size_t Walk(Reader& reader) {
  imp::mcap::Message m;
  std::size_t n = 0;
  while (reader.Next(&m)) {
    imp::fuzz::Check(reader.channels().count(m.channel_id) == 1, "message on unknown channel");
    ++n;
  }
  imp::fuzz::Check(n == reader.message_count(), "Next() disagrees with message_count()");
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  std::size_t strict = 0;
  bool accepted = false;
  try {
    Reader reader = Reader::FromBytes(bytes, "fuzz.mcap");
    strict = Walk(reader);
    accepted = true;
  } catch (const imp::Error& e) {
    imp::fuzz::Check(std::string(e.what()).rfind("fuzz.mcap: offset ", 0) == 0,
                     std::string("error without its offset: ") + e.what());
  }
  try {
    Reader salvaged = Reader::FromBytes(bytes, "fuzz.mcap", Reader::Mode::kSalvage);
    const std::size_t kept = Walk(salvaged);
    imp::fuzz::Check(!accepted || kept >= strict, "salvage kept fewer messages than strict");
  } catch (const imp::Error& e) {
    imp::fuzz::Check(!imp::fuzz::HasMcapMagic(data, size),
                     std::string("salvage threw on content: ") + e.what());
  }
  return 0;
}
