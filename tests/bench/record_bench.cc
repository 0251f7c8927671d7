// Recorder figures (printed, not asserted):
//  1. imp::mcap::Writer alone: messages/s and MB/s into a file, per compression, for
//     JointState-sized CDR payloads.
//  2. imp_record through DDS: a best-effort JointState writer publishes at a fixed rate for 2 s;
//     the highest rate at which the recorder loses nothing (every header.seq present), per
//     compression. DDS domain 178.
// Usage: record_bench BIN_DIR [--vendor fastdds|cyclone]

#include <signal.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "imp/mcap/reader.h"
#include "imp/mcap/writer.h"
#include "imp/transport/cdr.h"
#include "imp/transport/transport.h"
#include "run/child_process.h"

namespace {

using namespace std::chrono_literals;
namespace tp = imp::transport;
namespace msg = imp::msg;
namespace contract = imp::contract;
using Clock = std::chrono::steady_clock;

constexpr int kDomain = 178;

msg::JointState Sample(std::uint64_t i) {
  msg::JointState s;
  s.header.seq = i;
  s.header.stamp_ns = 1'000'000 * i;
  s.header.source = "record_bench";
  s.t_s = 0.0025 * static_cast<double>(i);
  s.q_rad = {0.1 + 1e-6 * static_cast<double>(i), 0.2};
  s.qd_rad_s = {1e-3, -2e-3};
  s.tau_applied_Nm = {12.0, -3.0};
  return s;
}

void WriterThroughput(const std::string& dir) {
  std::printf("mcap::Writer alone (JointState payloads, %zu bytes each):\n",
              tp::SerializeCdr(Sample(1)).size());
  for (const char* name : {"none", "zstd", "lz4"}) {
    imp::mcap::WriterOptions options;
    options.compression = imp::mcap::ParseCompression(name);
    const std::string path = dir + "/writer_" + name + ".mcap";
    constexpr std::uint64_t kN = 400'000;
    const auto start = Clock::now();
    std::uint64_t file_bytes = 0, payload_bytes = 0;
    {
      imp::mcap::Writer w(path, options);
      const auto schema =
          w.AddSchema("imp_msgs::JointState", "omgidl", std::string(tp::ImpedanceIdl()));
      const auto channel = w.AddChannel(schema, "imp/joint_state", "cdr", {});
      for (std::uint64_t i = 0; i < kN; ++i) {
        const std::vector<std::uint8_t> data = tp::SerializeCdr(Sample(i));
        payload_bytes += data.size();
        w.Write(channel, static_cast<std::uint32_t>(i), 1'000'000 * i, 1'000'000 * i, data.data(),
                data.size());
      }
      w.Close();
      file_bytes = w.bytes_written();
    }
    const double s = std::chrono::duration<double>(Clock::now() - start).count();
    std::printf("  %-5s %9.0f msg/s  %6.1f MB/s of messages  file %6.1f B/msg\n", name,
                static_cast<double>(kN) / s, static_cast<double>(payload_bytes) / s / 1e6,
                static_cast<double>(file_bytes) / static_cast<double>(kN));
  }
}

bool Exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

/// Publishes `rate` JointStates per second for 2 s to a fresh imp_record; returns the messages
/// it recorded and sets `*lost` to the sequence numbers missing from the file, `*achieved` to
/// the rate the writer actually reached [msg/s].
std::uint64_t RecordAtRate(const std::string& bin, const std::string& dir, tp::Vendor vendor,
                           const char* compression, double rate, std::uint64_t* lost,
                           std::uint64_t* sent, double* achieved) {
  const std::string file = dir + "/rate.mcap", ready = dir + "/rate.ready";
  std::remove(file.c_str());
  std::remove(ready.c_str());
  tp::ParticipantConfig pc;
  pc.vendor = vendor;
  pc.domain_id = kDomain;
  pc.name = "record_bench";
  auto participant = tp::CreateParticipant(pc);
  contract::TopicQos
      qos;  // the wall-clock periodic class without deadline: best effort, keep last 1
  auto writer = participant->CreateWriter<msg::JointState>("imp/joint_state", qos);
  imp::tools::ChildProcess recorder(
      "imp_record",
      {bin + "/imp_record", "--domain", std::to_string(kDomain), "--clock", "wall", "--vendor",
       std::string(tp::ToString(vendor)), "--allow", "imp/joint_state", "--compression",
       compression, "--output", file, "--ready-file", ready},
      dir + "/recorder.log");
  const auto give_up = Clock::now() + 30s;
  while (!Exists(ready) && Clock::now() < give_up) std::this_thread::sleep_for(5ms);
  writer.WaitForMatch(1, 10s);
  const auto period = std::chrono::duration<double>(1.0 / rate);
  const auto start = Clock::now();
  const auto n = static_cast<std::uint64_t>(rate * 2.0);
  for (std::uint64_t i = 0; i < n; ++i) {
    std::this_thread::sleep_until(
        start + std::chrono::duration_cast<Clock::duration>(period * static_cast<double>(i)));
    writer.Write(Sample(i));
  }
  *sent = n;
  *achieved = static_cast<double>(n) / std::chrono::duration<double>(Clock::now() - start).count();
  recorder.Stop(SIGINT, 30s);
  imp::mcap::Reader reader(file);
  std::vector<bool> seen(n, false);
  imp::mcap::Message m;
  std::uint64_t count = 0;
  while (reader.Next(&m)) {
    const auto s = tp::DeserializeCdr<msg::JointState>(m.data.data(), m.data.size());
    if (s.header.seq < n) seen[s.header.seq] = true;
    ++count;
  }
  *lost = 0;
  for (bool b : seen) *lost += b ? 0 : 1;
  return count;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: record_bench BIN_DIR [--vendor fastdds|cyclone]\n");
    return 2;
  }
  const std::string bin = argv[1];
  const tp::Vendor vendor = argc >= 4 && std::string(argv[2]) == "--vendor"
                                ? tp::ParseVendor(argv[3])
                                : tp::Vendor::kFastDds;
  char tmpl[] = "/tmp/record_bench_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  WriterThroughput(dir);
  std::printf("imp_record through DDS (%s, best-effort JointState writer, 2 s per rate):\n",
              std::string(tp::ToString(vendor)).c_str());
  for (const char* compression : {"none", "zstd", "lz4"}) {
    double best = 0;
    bool lost_some = false;
    for (double rate : {5000.0, 20000.0, 80000.0, 160000.0, 320000.0}) {
      std::uint64_t lost = 0, sent = 0;
      double achieved = 0;
      const std::uint64_t got =
          RecordAtRate(bin, dir, vendor, compression, rate, &lost, &sent, &achieved);
      std::printf(
          "  %-5s %7.0f msg/s asked, %7.0f reached: %7llu sent, %7llu recorded, %6llu missing\n",
          compression, rate, achieved, static_cast<unsigned long long>(sent),
          static_cast<unsigned long long>(got), static_cast<unsigned long long>(lost));
      std::fflush(stdout);
      if (lost > 0) {
        lost_some = true;
        break;
      }
      best = std::max(best, achieved);
    }
    std::printf("  %-5s sustained without loss: %s%.0f msg/s%s\n", compression,
                lost_some ? "" : "at least ", best,
                lost_some ? "" : " (every rate the writer reached; the writer is the limit)");
  }
  std::string cleanup = "rm -rf " + dir;
  return std::system(cleanup.c_str()) == 0 ? 0 : 1;
}
