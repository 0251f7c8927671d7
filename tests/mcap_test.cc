// imp::mcap: write/read round trips with every compression, chunk and message indexes, split
// files, recovery of a cut file, and clear errors (never a crash) on corrupt or truncated input.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "imp/error.h"
#include "imp/mcap/reader.h"
#include "imp/mcap/writer.h"

namespace imp::mcap {
namespace {

namespace fs = std::filesystem;

/// A fresh directory per test (parallel ctest runs each test in its own process).
fs::path TempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  const fs::path dir = fs::temp_directory_path() / ("imp_mcap_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::uint8_t> Payload(int i) {
  std::vector<std::uint8_t> p(static_cast<std::size_t>(8 + i % 40));
  for (std::size_t k = 0; k < p.size(); ++k) p[k] = static_cast<std::uint8_t>(i * 31 + k);
  return p;
}

/// Writes `n` messages alternating over two channels; returns the writer's paths.
std::vector<std::string> WriteFile(const std::string& path, WriterOptions options, int n) {
  Writer writer(path, options);
  const std::uint16_t schema = writer.AddSchema("imp_msgs::JointState", "omgidl", "module m {};");
  const std::uint16_t a =
      writer.AddChannel(schema, "imp/joint_state", "cdr", {{"type", "imp_msgs::JointState"}});
  const std::uint16_t b = writer.AddChannel(schema, "imp/other", "cdr", {{"qos", "reliable"}});
  writer.AddMetadata("start", {{"who", "test"}});
  for (int i = 0; i < n; ++i) {
    const std::vector<std::uint8_t> p = Payload(i);
    writer.Write(i % 2 == 0 ? a : b, static_cast<std::uint32_t>(i / 2),
                 1'000'000'000ull + 1'000'000ull * static_cast<std::uint64_t>(i),
                 999'000'000ull + static_cast<std::uint64_t>(i), p.data(), p.size());
  }
  writer.AddMetadata("lost_samples", {{"imp/joint_state", "0"}});
  writer.Close();
  return writer.paths();
}

/// Reads every message of `path` and checks it against what WriteFile wrote, from `first` on.
int CheckFile(const std::string& path, int first) {
  Reader reader(path);
  EXPECT_TRUE(reader.finalised());
  EXPECT_EQ(reader.channels().size(), 2u);
  EXPECT_EQ(reader.channels().at(0).topic, "imp/joint_state");
  EXPECT_EQ(reader.channels().at(0).schema_name, "imp_msgs::JointState");
  EXPECT_EQ(reader.channels().at(0).message_encoding, "cdr");
  EXPECT_EQ(reader.channels().at(0).metadata.at("type"), "imp_msgs::JointState");
  EXPECT_EQ(reader.schemas().at(1).encoding, "omgidl");
  Message m;
  int i = first;
  while (reader.Next(&m)) {
    EXPECT_EQ(m.channel_id, i % 2 == 0 ? 0 : 1) << i;
    EXPECT_EQ(m.sequence, static_cast<std::uint32_t>(i / 2));
    EXPECT_EQ(m.log_time_ns, 1'000'000'000ull + 1'000'000ull * static_cast<std::uint64_t>(i));
    EXPECT_EQ(m.publish_time_ns, 999'000'000ull + static_cast<std::uint64_t>(i));
    EXPECT_EQ(m.data, Payload(i));
    ++i;
  }
  return i - first;
}

class McapCompressionTest : public ::testing::TestWithParam<Compression> {};

TEST_P(McapCompressionTest, RoundTripWithSmallChunks) {
  const fs::path dir = TempDir();
  WriterOptions options;
  options.compression = GetParam();
  options.chunk_size = 1000;  // many chunks
  const auto paths = WriteFile((dir / "rt.mcap").string(), options, 500);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_EQ(CheckFile(paths[0], 0), 500);
  Reader reader(paths[0]);
  EXPECT_GT(reader.chunk_count(), 10u);
  const auto metadata = reader.metadata();
  ASSERT_EQ(metadata.size(), 2u);
  EXPECT_EQ(metadata[0].first, "start");
  EXPECT_EQ(metadata[1].first, "lost_samples");
  EXPECT_EQ(metadata[1].second.at("imp/joint_state"), "0");
}

INSTANTIATE_TEST_SUITE_P(All, McapCompressionTest,
                         ::testing::Values(Compression::kNone, Compression::kZstd,
                                           Compression::kLz4),
                         [](const auto& info) {
                           const std::string_view s = ToString(info.param);
                           return s.empty() ? std::string("none") : std::string(s);
                         });

TEST(McapTest, CompressionNames) {
  EXPECT_EQ(ParseCompression("none"), Compression::kNone);
  EXPECT_EQ(ParseCompression("zstd"), Compression::kZstd);
  EXPECT_EQ(ParseCompression("lz4"), Compression::kLz4);
  EXPECT_THROW(ParseCompression("gzip"), Error);
}

TEST(McapTest, SplitBySizeGivesNumberedCompleteFiles) {
  const fs::path dir = TempDir();
  WriterOptions options;
  options.chunk_size = 2000;
  options.split_size_bytes = 8000;
  const auto paths = WriteFile((dir / "split.mcap").string(), options, 1000);
  ASSERT_GT(paths.size(), 2u);
  EXPECT_EQ(fs::path(paths[0]).filename(), "split_000.mcap");
  EXPECT_EQ(fs::path(paths[1]).filename(), "split_001.mcap");
  int total = 0;
  for (const std::string& p : paths) total += CheckFile(p, total);
  EXPECT_EQ(total, 1000);
}

TEST(McapTest, SplitByDuration) {
  const fs::path dir = TempDir();
  WriterOptions options;
  options.split_duration_ns = 100'000'000;  // 100 ms of log time = 100 messages
  const auto paths = WriteFile((dir / "dur.mcap").string(), options, 450);
  ASSERT_EQ(paths.size(), 5u);
  int total = 0;
  for (const std::string& p : paths) total += CheckFile(p, total);
  EXPECT_EQ(total, 450);
}

std::vector<std::uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteBytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

TEST(McapTest, EveryTruncationGivesAClearErrorAndRecoveryKeepsCompleteChunks) {
  const fs::path dir = TempDir();
  WriterOptions options;
  options.compression = Compression::kZstd;
  options.chunk_size = 600;
  const std::string path = (dir / "cut.mcap").string();
  WriteFile(path, options, 120);
  const std::vector<std::uint8_t> whole = ReadBytes(path);
  const std::string cut = (dir / "cut_prefix.mcap").string();
  const std::string fixed = (dir / "fixed.mcap").string();
  std::size_t previous = 0;
  for (std::size_t n = 0; n < whole.size(); n += 11) {
    WriteBytes(cut, std::vector<std::uint8_t>(whole.begin(), whole.begin() + static_cast<long>(n)));
    try {
      Reader reader(cut);
      ADD_FAILURE() << "a file cut at " << n << " bytes was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(cut), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("offset"), std::string::npos) << e.what();
    }
    if (n < 8) continue;  // not even the magic: nothing to recover
    const RecoverResult r = Recover(cut, fixed, Compression::kLz4);
    // The recovered file is valid and holds an unbroken prefix of the messages, growing with n.
    if (r.messages > 0) {
      EXPECT_EQ(CheckFile(fixed, 0), static_cast<int>(r.messages)) << n;
    } else {
      EXPECT_TRUE(Reader(fixed).finalised());
    }
    EXPECT_GE(r.messages, previous) << n;
    previous = r.messages;
  }
  EXPECT_GT(previous, 100u);  // the last complete chunk is close to the end
}

TEST(McapTest, CorruptBytesNeverCrash) {
  const fs::path dir = TempDir();
  for (Compression c : {Compression::kNone, Compression::kZstd, Compression::kLz4}) {
    WriterOptions options;
    options.compression = c;
    options.chunk_size = 500;
    const std::string path = (dir / "good.mcap").string();
    WriteFile(path, options, 60);
    const std::vector<std::uint8_t> whole = ReadBytes(path);
    int rejected = 0;
    for (std::size_t at = 0; at < whole.size(); ++at) {  // every byte, in memory
      std::vector<std::uint8_t> bytes = whole;
      bytes[at] ^= 0x5a;
      try {
        Reader reader = Reader::FromBytes(bytes, "bad.mcap");
        Message m;
        while (reader.Next(&m)) {
        }
      } catch (const Error& e) {
        ++rejected;
        EXPECT_NE(std::string(e.what()).find("bad.mcap: offset"), std::string::npos) << e.what();
      }
      if (at < 8) {
        EXPECT_THROW(Reader::FromBytes(bytes, "bad.mcap", Reader::Mode::kSalvage), Error);
        continue;  // not MCAP at all
      }
      // Never throws on content, and what it keeps is written out as a valid file.
      Reader salvaged = Reader::FromBytes(bytes, "bad.mcap", Reader::Mode::kSalvage);
      const std::string fixed = (dir / "salvaged.mcap").string();
      const RecoverResult r = Recover(salvaged, "bad.mcap", fixed, Compression::kNone);
      EXPECT_EQ(Reader(fixed).message_count(), r.messages) << at;
    }
    EXPECT_GT(rejected, 0);
  }
}

/// Offsets of the top-level chunk records of a finalised file, walked by opcode and length.
std::vector<std::size_t> ChunkOffsets(const std::vector<std::uint8_t>& bytes) {
  std::vector<std::size_t> chunks;
  std::size_t pos = 8;
  while (pos + 9 <= bytes.size() && bytes[pos] != 0x0F) {  // up to the data end record
    if (bytes[pos] == 0x06) chunks.push_back(pos);
    std::uint64_t length = 0;
    for (int k = 7; k >= 0; --k)
      length = length << 8 | bytes[pos + 1 + static_cast<std::size_t>(k)];
    pos += 9 + static_cast<std::size_t>(length);
  }
  return chunks;
}

/// One damaged byte in chunk 5 of 18: where it is flipped, in the chunk's records or in the
/// record's length (then the framing after it is lost and the scan must resynchronise).
struct Damage {
  Compression compression;
  std::size_t at;  ///< offset within the chunk record; SIZE_MAX: the middle of the record
};

class McapRecoverDamageTest : public ::testing::TestWithParam<Damage> {};

TEST_P(McapRecoverDamageTest, KeepsEveryIntactChunkBeforeAndAfterADamagedOne) {
  const fs::path dir = TempDir();
  const std::string path = (dir / "18_chunks.mcap").string();
  constexpr int kChunks = 18;
  constexpr int kPerChunk = 20;
  {
    WriterOptions options;
    options.compression = GetParam().compression;
    Writer writer(path, options);
    const std::uint16_t schema = writer.AddSchema("imp_msgs::JointState", "omgidl", "module m {};");
    const std::uint16_t a = writer.AddChannel(schema, "imp/joint_state", "cdr", {});
    const std::uint16_t b = writer.AddChannel(schema, "imp/other", "cdr", {});
    for (int i = 0; i < kChunks * kPerChunk; ++i) {
      const std::vector<std::uint8_t> p = Payload(i);
      writer.Write(i % 2 == 0 ? a : b, static_cast<std::uint32_t>(i / 2),
                   1'000'000'000ull + 1'000'000ull * static_cast<std::uint64_t>(i),
                   999'000'000ull + static_cast<std::uint64_t>(i), p.data(), p.size());
      if ((i + 1) % kPerChunk == 0) writer.Flush();  // one chunk per kPerChunk messages
    }
    writer.Close();
  }
  std::vector<std::uint8_t> bytes = ReadBytes(path);
  const std::vector<std::size_t> chunks = ChunkOffsets(bytes);
  ASSERT_EQ(chunks.size(), static_cast<std::size_t>(kChunks));
  const std::size_t chunk5 = chunks[4];
  const std::size_t at =
      GetParam().at == SIZE_MAX ? (chunk5 + chunks[5]) / 2 : chunk5 + GetParam().at;
  bytes[at] ^= 0x5a;
  const std::string damaged = (dir / "damaged.mcap").string();
  WriteBytes(damaged, bytes);
  EXPECT_THROW(Reader{damaged}, Error);

  const std::string fixed = (dir / "recovered.mcap").string();
  const RecoverResult r = Recover(damaged, fixed, Compression::kZstd);
  ASSERT_FALSE(r.damage.empty());
  EXPECT_NE(r.damage[0].find("offset"), std::string::npos) << r.damage[0];
  if (GetParam().at == SIZE_MAX) {  // a damaged record: exactly that chunk is lost
    EXPECT_EQ(r.chunks, static_cast<std::size_t>(kChunks - 1));
    EXPECT_EQ(r.messages, static_cast<std::size_t>((kChunks - 1) * kPerChunk));
  }
  // The recovered file is finalised (summary rebuilt) and holds every message of the other 17
  // chunks, in order and as written; chunk 5 whole or not at all (a longer length can still
  // frame it intact, and the scan resynchronises on the records after it).
  Reader reader(fixed);
  EXPECT_TRUE(reader.finalised());
  std::vector<int> kept;
  Message m;
  while (reader.Next(&m)) {
    const int i = static_cast<int>((m.log_time_ns - 1'000'000'000ull) / 1'000'000ull);
    EXPECT_EQ(m.channel_id, i % 2 == 0 ? 0 : 1) << i;
    EXPECT_EQ(m.sequence, static_cast<std::uint32_t>(i / 2));
    EXPECT_EQ(m.data, Payload(i));
    kept.push_back(i);
  }
  std::vector<int> expected;
  const bool chunk5_kept = std::find(kept.begin(), kept.end(), 4 * kPerChunk) != kept.end();
  for (int i = 0; i < kChunks * kPerChunk; ++i) {
    if (i / kPerChunk != 4 || chunk5_kept) expected.push_back(i);
  }
  EXPECT_EQ(kept, expected);
  EXPECT_EQ(r.messages, expected.size());
}

INSTANTIATE_TEST_SUITE_P(
    All, McapRecoverDamageTest,
    ::testing::Values(Damage{Compression::kNone, SIZE_MAX}, Damage{Compression::kZstd, SIZE_MAX},
                      Damage{Compression::kLz4, SIZE_MAX}, Damage{Compression::kZstd, 1},
                      Damage{Compression::kZstd, 3}, Damage{Compression::kNone, 2}),
    [](const auto& info) {
      const std::string_view s = ToString(info.param.compression);
      return (s.empty() ? std::string("none") : std::string(s)) +
             (info.param.at == SIZE_MAX ? "_records"
                                        : "_length_byte_" + std::to_string(info.param.at));
    });

TEST(McapTest, RefusesWhatIsNotARegularFileOfBoundedSize) {
  const fs::path dir = TempDir();
  const auto refused = [](const std::string& path, const std::string& why) {
    try {
      Reader reader(path);
      ADD_FAILURE() << path << " was read";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path + ": " + why), std::string::npos) << e.what();
    }
    EXPECT_THROW(Reader::Salvage(path), Error) << path;
  };
  refused(dir.string(), "not a regular file (a directory)");
  refused("/dev/zero", "not a regular file (a device)");
  const std::string fifo = (dir / "fifo.mcap").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  refused(fifo, "not a regular file (a FIFO)");  // neither waits for a writer nor reads forever
  const std::string huge = (dir / "huge.mcap").string();
  std::ofstream(huge).close();
  fs::resize_file(huge, kMaxFileBytes + 1);  // sparse: no disk used
  refused(huge, "4294967297 bytes, larger than the limit of 4 GiB");
}

TEST(McapTest, NotAnMcapFile) {
  const fs::path dir = TempDir();
  const std::string path = (dir / "text.mcap").string();
  WriteBytes(path, {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'});
  EXPECT_THROW(Reader{path}, Error);
  EXPECT_THROW(Reader{(dir / "missing.mcap").string()}, Error);
  EXPECT_THROW(Writer((dir / "no/such/dir/x.mcap").string(), WriterOptions{}), Error);
}

TEST(McapTest, WriterRejectsUnknownIds) {
  const fs::path dir = TempDir();
  Writer writer((dir / "ids.mcap").string(), WriterOptions{});
  EXPECT_THROW(writer.AddChannel(3, "t", "cdr", {}), Error);
  const std::uint8_t byte = 1;
  EXPECT_THROW(writer.Write(0, 0, 0, 0, &byte, 1), Error);
}

}  // namespace
}  // namespace imp::mcap
