// The RDT codec against byte vectors written by hand from the protocol description: request of
// 8 bytes big-endian (uint16 header 0x1234, uint16 command, uint32 sample count), record of 36
// bytes big-endian (uint32 rdt_sequence, ft_sequence, status, int32 Fx Fy Fz Tx Ty Tz counts).

#include "force_sensor/rdt.h"

#include <gtest/gtest.h>

#include <vector>

namespace imp::rdt {
namespace {

using Bytes = std::vector<std::uint8_t>;

template <std::size_t N>
Bytes ToBytes(const std::array<std::uint8_t, N>& a) {
  return Bytes(a.begin(), a.end());
}

TEST(RdtRequest, StartRealTimeEndlessIsTheDocumentedEightBytes) {
  EXPECT_EQ(ToBytes(EncodeRequest({Command::kStartRealTime, 0})),
            (Bytes{0x12, 0x34, 0x00, 0x02, 0x00, 0x00, 0x00, 0x00}));
}

TEST(RdtRequest, EveryCommandAndASampleCountAreBigEndian) {
  EXPECT_EQ(ToBytes(EncodeRequest({Command::kStop, 0})),
            (Bytes{0x12, 0x34, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}));
  EXPECT_EQ(ToBytes(EncodeRequest({Command::kStartBuffered, 1000})),
            (Bytes{0x12, 0x34, 0x00, 0x03, 0x00, 0x00, 0x03, 0xE8}));
  EXPECT_EQ(ToBytes(EncodeRequest({Command::kSetSoftwareBias, 0})),
            (Bytes{0x12, 0x34, 0x00, 0x42, 0x00, 0x00, 0x00, 0x00}));
  EXPECT_EQ(ToBytes(EncodeRequest({Command::kStartRealTime, 0x01020304})),
            (Bytes{0x12, 0x34, 0x00, 0x02, 0x01, 0x02, 0x03, 0x04}));
}

TEST(RdtRequest, DecodesWhatItEncodesAndRefusesAnythingElse) {
  const Bytes start{0x12, 0x34, 0x00, 0x03, 0x00, 0x00, 0x00, 0x0A};
  const auto r = DecodeRequest(start.data(), start.size());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->command, Command::kStartBuffered);
  EXPECT_EQ(r->sample_count, 10u);
  const Bytes wrong_header{0x34, 0x12, 0x00, 0x02, 0x00, 0x00, 0x00, 0x00};
  const Bytes unknown_command{0x12, 0x34, 0x00, 0x07, 0x00, 0x00, 0x00, 0x00};
  EXPECT_FALSE(DecodeRequest(wrong_header.data(), wrong_header.size()));
  EXPECT_FALSE(DecodeRequest(unknown_command.data(), unknown_command.size()));
  EXPECT_FALSE(DecodeRequest(start.data(), 7));
  const Bytes long_one{0x12, 0x34, 0x00, 0x02, 0x00, 0x00, 0x00, 0x00, 0x00};
  EXPECT_FALSE(DecodeRequest(long_one.data(), long_one.size()));
}

// rdt_sequence 1, ft_sequence 0x00ABCDEF, status 0x80000000, Fx 1000000, Fy -1, Fz -2000000,
// Tx 0x7FFFFFFF, Ty INT32_MIN, Tz 0x00000010.
const Bytes kRecord{0x00, 0x00, 0x00, 0x01,   // rdt_sequence
                    0x00, 0xAB, 0xCD, 0xEF,   // ft_sequence
                    0x80, 0x00, 0x00, 0x00,   // status
                    0x00, 0x0F, 0x42, 0x40,   // Fx = 1 000 000
                    0xFF, 0xFF, 0xFF, 0xFF,   // Fy = -1
                    0xFF, 0xE1, 0x7B, 0x80,   // Fz = -2 000 000
                    0x7F, 0xFF, 0xFF, 0xFF,   // Tx = 2^31 - 1
                    0x80, 0x00, 0x00, 0x00,   // Ty = -2^31
                    0x00, 0x00, 0x00, 0x10};  // Tz = 16

TEST(RdtRecord, DecodesTheHandWrittenRecord) {
  ASSERT_EQ(kRecord.size(), kRecordBytes);
  const auto r = DecodeRecord(kRecord.data(), kRecord.size());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->rdt_sequence, 1u);
  EXPECT_EQ(r->ft_sequence, 0x00ABCDEFu);
  EXPECT_EQ(r->status, 0x80000000u);
  EXPECT_EQ(r->counts,
            (std::array<std::int32_t, 6>{1000000, -1, -2000000, 2147483647, -2147483647 - 1, 16}));
}

TEST(RdtRecord, EncodesTheSameBytes) {
  Record r;
  r.rdt_sequence = 1;
  r.ft_sequence = 0x00ABCDEF;
  r.status = 0x80000000u;
  r.counts = {1000000, -1, -2000000, 2147483647, -2147483647 - 1, 16};
  EXPECT_EQ(ToBytes(EncodeRecord(r)), kRecord);
}

TEST(RdtRecord, AnythingButThirtySixBytesIsRefused) {
  EXPECT_FALSE(DecodeRecord(kRecord.data(), 35));
  Bytes longer = kRecord;
  longer.push_back(0);
  EXPECT_FALSE(DecodeRecord(longer.data(), longer.size()));
  EXPECT_FALSE(DecodeRecord(kRecord.data(), 0));
}

TEST(RdtCounts, CountsPerUnitConvertBothWays) {
  const Calibration c{1e6, 1e3};
  const Vec6 w = ToWrench({1000000, -1, -2000000, 1500, -250, 0}, c);
  EXPECT_DOUBLE_EQ(w(0), 1.0);
  EXPECT_DOUBLE_EQ(w(1), -1e-6);
  EXPECT_DOUBLE_EQ(w(2), -2.0);
  EXPECT_DOUBLE_EQ(w(3), 1.5);
  EXPECT_DOUBLE_EQ(w(4), -0.25);
  EXPECT_DOUBLE_EQ(w(5), 0.0);
  EXPECT_EQ(ToCounts(w, c), (std::array<std::int32_t, 6>{1000000, -1, -2000000, 1500, -250, 0}));
}

TEST(RdtCounts, BeyondTheGaugeRangeClampsAndNaNIsZero) {
  const Calibration c{1e6, 1e6};
  Vec6 w;
  w << 1e6, -1e6, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity(), 0.4e-6;
  EXPECT_EQ(ToCounts(w, c), (std::array<std::int32_t, 6>{2147483647, -2147483647 - 1, 0, 2147483647,
                                                         -2147483647 - 1, 0}));
}

}  // namespace
}  // namespace imp::rdt
