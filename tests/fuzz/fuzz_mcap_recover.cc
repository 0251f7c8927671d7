// libFuzzer harness: imp_mcap recover (imp::mcap::Recover) on arbitrary bytes.
//
// Invariants: an input with the MCAP magic is always recovered, never refused on content; the
// recovered file passes the strict reader (complete, CRCs, summary), is finalised, and holds
// exactly the salvaged messages, in order, with their channels' topics, times and payloads.

#include <unistd.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "imp/error.h"
#include "imp/mcap/reader.h"

namespace {

using imp::mcap::Compression;
using imp::mcap::Message;
using imp::mcap::Reader;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::optional<Reader> opened;
  try {
    opened.emplace(Reader::FromBytes({data, data + size}, "fuzz.mcap", Reader::Mode::kSalvage));
  } catch (const imp::Error& e) {
    imp::fuzz::Check(!imp::fuzz::HasMcapMagic(data, size),
                     std::string("salvage threw on content: ") + e.what());
    return 0;
  }
  Reader& salvaged = *opened;
  const std::string out = "/tmp/imp_fuzz_" + std::to_string(::getpid()) + "_recovered.mcap";
  const Compression compressions[] = {Compression::kNone, Compression::kZstd, Compression::kLz4};
  const imp::mcap::RecoverResult r =
      imp::mcap::Recover(salvaged, "fuzz.mcap", out, compressions[size % 3]);
  imp::fuzz::Check(r.messages == salvaged.message_count(), "Recover dropped salvaged messages");
  Reader recovered(out);  // strict: throws (and so crashes the harness) unless valid
  imp::fuzz::Check(recovered.finalised(), "recovered file not finalised");
  imp::fuzz::Check(recovered.message_count() == r.messages, "recovered file lost messages");
  salvaged.Rewind();
  Message a;
  Message b;
  while (salvaged.Next(&a)) {
    imp::fuzz::Check(recovered.Next(&b), "recovered file ends early");
    imp::fuzz::Check(a.log_time_ns == b.log_time_ns && a.publish_time_ns == b.publish_time_ns &&
                         a.sequence == b.sequence && a.data == b.data,
                     "recovered message differs");
    imp::fuzz::Check(
        salvaged.channels().at(a.channel_id).topic == recovered.channels().at(b.channel_id).topic,
        "recovered message on another topic");
  }
  ::unlink(out.c_str());
  return 0;
}
