// imp_record for real (label "system"): recordings of the paper's experiment made through
// imp_run --record are read back by an independent MCAP implementation (@mcap/core, Node.js,
// tests/mcap_interop) and by imp::mcap; the recorder is interrupted (SIGINT), killed (SIGKILL)
// or runs out of disk mid-run, and the control run goes on unharmed (the failure reported in
// the JSON, the log and Diagnostics); the live view, another observer, killed mid-run likewise;
// a wall-clock run reports its lost-sample count. DDS domains 160..179, 70.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "imp/error.h"
#include "imp/mcap/reader.h"
#include "run/child_process.h"
#include "support/command.h"

namespace imp {
namespace {

using namespace std::chrono_literals;

using test::CommandResult;
using test::Execute;
using test::ReadText;
using test::WaitUntil;

std::string Bin(const std::string& exe) { return std::string(IMP_BIN_DIR) + "/" + exe; }

std::string Tmp(const std::string& name) { return ::testing::TempDir() + "imp_record_" + name; }

/// A fresh log directory per test (other suites also log into the temporary directory).
std::string LogDir(const std::string& tag) {
  const std::string dir = Tmp("logs_" + tag);
  Execute("rm -rf " + dir + " && mkdir -p " + dir);
  return dir;
}

/// The independent reader: @mcap/core + OMG IDL decoding (tests/mcap_interop/check_recording.js).
CommandResult NodeCheck(const std::string& file, const std::string& args) {
  return Execute(std::string(IMP_NODE) + " " + IMP_INTEROP_DIR + "/check_recording.js " + file +
                 " " + args);
}

/// The last JSON object of `out` (check_recording.js's summary, imp_run's line); null if none.
Json LastJson(const std::string& out) {
  const std::vector<std::string> lines = test::JsonLines(out);
  return lines.empty() ? Json() : test::ParseJson(lines.back());
}

/// The count under `key` of the last JSON object of `out`, a number or (MCAP metadata) a
/// decimal string; -1 if absent.
long long Count(const std::string& out, const std::string& key) {
  const Json j = LastJson(out);
  if (!j.is_object() || !j.contains(key)) return -1;
  return j[key].is_string() ? std::stoll(j[key].get<std::string>()) : j[key].get<long long>();
}

std::uint64_t FileSize(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
}

/// A complete chunk of an MCAP file: where its record starts, its content length, its messages.
struct RawChunk {
  std::size_t offset;
  std::size_t length;
  std::size_t messages;
};

/// The complete chunks of a (possibly cut) MCAP file with uncompressed chunks, found by a walk
/// over the raw records independent of imp::mcap.
std::vector<RawChunk> CompleteChunks(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> b{std::istreambuf_iterator<char>(in),
                                     std::istreambuf_iterator<char>()};
  auto u64 = [&](std::size_t at) {
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = v << 8 | b[at + static_cast<std::size_t>(i)];
    return v;
  };
  std::vector<RawChunk> chunks;
  std::size_t pos = 8;
  while (pos + 9 <= b.size()) {
    const unsigned char op = b[pos];
    const std::uint64_t len = u64(pos + 1);
    if (pos + 9 + len > b.size()) break;  // cut here
    if (op == 0x06) {                     // chunk: start, end, size, crc, compression "", records
      const std::size_t records = pos + 9 + 8 + 8 + 8 + 4 + 4 + 8;
      const std::size_t end = pos + 9 + len;
      std::size_t count = 0;
      for (std::size_t r = records; r + 9 <= end; r += 9 + u64(r + 1)) count += b[r] == 0x05;
      chunks.push_back({pos, static_cast<std::size_t>(len), count});
    }
    pos += 9 + len;
  }
  return chunks;
}

/// Messages in the complete, uncompressed chunks of a (possibly cut) MCAP file.
std::size_t MessagesInCompleteChunks(const std::string& path) {
  std::size_t count = 0;
  for (const RawChunk& c : CompleteChunks(path)) count += c.messages;
  return count;
}

// --- the paper's experiment, recorded in lockstep, read by @mcap/core ---------------------------

struct InteropCase {
  const char* compression;
  const char* vendor;
  int domain;
};

/// Issue 18, row 7: one byte flipped inside a middle chunk of a real recording; imp_mcap recover
/// keeps every other chunk, and @mcap/core reads the result through its rebuilt summary
/// (statistics, chunk and message indexes) with exactly the messages of the other chunks.
void DamagedMiddleChunkIsRecoveredAroundIt(const std::string& file) {
  const std::vector<RawChunk> chunks = CompleteChunks(file);
  ASSERT_GE(chunks.size(), 3u) << "too few chunks to damage one in the middle";
  const RawChunk& victim = chunks[chunks.size() / 2];
  std::size_t total = 0;
  for (const RawChunk& k : chunks) total += k.messages;
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(static_cast<std::streamoff>(victim.offset + 9 + victim.length / 2));
  const char byte = static_cast<char>(f.get() ^ 0x5a);
  f.seekp(static_cast<std::streamoff>(victim.offset + 9 + victim.length / 2));
  f.put(byte);
  f.close();
  const std::string fixed = file + ".recovered.mcap";
  const CommandResult recover = Execute(Bin("imp_mcap") + " recover " + file + " " + fixed);
  ASSERT_EQ(recover.status, 0) << recover.out;
  EXPECT_NE(recover.out.find("skipped: "), std::string::npos) << recover.out;
  const CommandResult check = NodeCheck(fixed, "--topics 11");
  ASSERT_EQ(check.status, 0) << check.out;
  EXPECT_EQ(Count(check.out, "messages"), static_cast<long long>(total - victim.messages))
      << check.out;
  EXPECT_GT(Count(check.out, "chunks"), 0) << check.out;
}

class RecordInteropTest : public ::testing::TestWithParam<InteropCase> {};

TEST_P(RecordInteropTest, LockstepRecordingReadsBackCompletelyWithMcapCore) {
  const InteropCase c = GetParam();
  const std::string file = Tmp(std::string("interop_") + c.compression + "_" + c.vendor + ".mcap");
  std::remove(file.c_str());
  const CommandResult run =
      Execute(Bin("imp_run") + " --law tanhd --json --logs " +
              LogDir(std::string("interop_") + c.compression + "_" + c.vendor) + " --vendor " +
              c.vendor + " --domain " + std::to_string(c.domain) + " --record " + file +
              " --record-compression " + c.compression);
  ASSERT_EQ(run.status, 0) << run.out;
  // 4000 steps of 2.5 ms; 11 topics, each with messages.
  const CommandResult check =
      NodeCheck(file, "--no-gaps --min-messages 36000 --topics 11 --steps 4000");
  ASSERT_EQ(check.status, 0) << check.out;
  std::printf("%s", check.out.c_str());
  EXPECT_GE(Count(check.out, "controller_states"), 4000);
  const Json lost = LastJson(check.out).value("lost_samples_metadata", Json());
  ASSERT_TRUE(lost.is_object()) << check.out;
  EXPECT_EQ(lost.value("total", ""), "0") << "lost samples in lockstep: " << check.out;

  mcap::Reader ours(file);  // and our own reader agrees
  EXPECT_TRUE(ours.finalised());
  EXPECT_EQ(static_cast<long long>(ours.message_count()), Count(check.out, "messages"));
  EXPECT_EQ(ours.channels().size(), 11u);
  if (std::string(c.compression) == "none") DamagedMiddleChunkIsRecoveredAroundIt(file);
}

INSTANTIATE_TEST_SUITE_P(
    Recorder, RecordInteropTest,
    ::testing::Values(InteropCase{"none", "fastdds", 160}, InteropCase{"zstd", "fastdds", 161},
                      InteropCase{"lz4", "fastdds", 162}, InteropCase{"zstd", "cyclone", 163}),
    [](const auto& info) { return std::string(info.param.compression) + "_" + info.param.vendor; });

// --- signals mid-run
// ------------------------------------------------------------------------------

/// imp_run --record (lockstep, one law, uncompressed chunks, --json) as a child of the test,
/// through `wrapper` (e.g. prlimit), and the pid of its imp_record child, found among imp_run's
/// own children.
struct RunWithRecorder {
  RunWithRecorder(const std::string& tag, int domain, std::vector<std::string> wrapper = {},
                  std::vector<std::string> extra = {})
      : file(Tmp(tag + ".mcap")),
        logs(LogDir(tag)),
        domain_(domain),
        wrapper_(std::move(wrapper)),
        extra_(std::move(extra)) {}
  /// Every participant's vendor (the kill -9 tests take one each). Before the lockstep state
  /// class kept the last 1,000 samples instead of all, a killed reader stalled the ControllerState
  /// writer on both vendors: Cyclone's write timed out (the controller exited with an error),
  /// Fast DDS livelocked at the stop (the controller or plant stuck 30 s, then SIGKILLed).
  std::string vendor = "fastdds";
  /// Starts imp_run recording into `file`.
  void Start() {
    std::remove(file.c_str());
    std::vector<std::string> argv = wrapper_;
    argv.insert(argv.end(), {Bin("imp_run"), "--law", "pd", "--json", "--domain",
                             std::to_string(domain_), "--vendor", vendor, "--logs", logs,
                             "--record", file, "--record-compression", "none"});
    argv.insert(argv.end(), extra_.begin(), extra_.end());
    run = std::make_unique<tools::ChildProcess>("imp_run", argv, logs + "/imp_run.log");
  }
  /// The recorder's pid (0 if imp_run has none running).
  pid_t RecorderPid() const { return ChildPid("imp_record"); }
  /// The pid of imp_run's child running `exe` (0 if none).
  pid_t ChildPid(const std::string& exe) const {
    const std::string self = std::to_string(run->pid());
    std::istringstream children(ReadText("/proc/" + self + "/task/" + self + "/children"));
    for (pid_t pid; children >> pid;) {
      if (ReadText("/proc/" + std::to_string(pid) + "/cmdline").find(exe) != std::string::npos) {
        return pid;
      }
    }
    return 0;
  }
  /// Waits until the recorder has flushed at least `bytes` (the run is under way).
  bool WaitMidRun(std::uint64_t bytes) {
    return WaitUntil([&] { return FileSize(file) >= bytes; }, 90s);
  }
  /// Waits until the file's complete chunks hold at least `messages` (a byte count is not
  /// enough: the recorder writes a chunk in several writes, so a size may end inside one);
  /// false if imp_run ended first.
  bool WaitCompleteMessages(std::size_t messages) {
    WaitUntil([&] { return MessagesInCompleteChunks(file) >= messages || run->Poll().has_value(); },
              90s);
    return !run->Poll().has_value() && MessagesInCompleteChunks(file) >= messages;
  }
  /// Waits for imp_run to end; its log.
  std::string WaitRunEnd() {
    WaitUntil([&] { return run->Poll().has_value(); }, 90s);
    return ReadText(logs + "/imp_run.log");
  }
  std::string file, logs;
  std::unique_ptr<tools::ChildProcess> run;

 private:
  int domain_;
  std::vector<std::string> wrapper_, extra_;
};

/// Every process of the system was stopped by the stop sequence: its log in `logs` ends with
/// the "stopped in mode" summary (no SIGKILL), and imp_run's log `run_log` names none that
/// did not stop.
void ExpectStoppedByTheStopSequence(const std::string& logs, const std::string& run_log) {
  for (const char* process :
       {"plant", "force_sensor", "joint_io", "trajectory_generator", "impedance_controller"}) {
    const std::string log = ReadText(logs + "/pd_" + process + ".log");
    EXPECT_NE(log.find(std::string(process) + ": stopped in mode"), std::string::npos)
        << process << " was not stopped by the stop sequence:\n"
        << log;
  }
  EXPECT_EQ(run_log.find("did not stop"), std::string::npos) << run_log;
}

/// The recorder ended during the run (`how`, as imp_run reports it), and that harmed nothing:
/// imp_run said so and went on to the task's end, every process of the system was stopped by
/// the stop sequence (its log ends with the "stopped in mode" summary: no SIGKILL), the table
/// and the JSON are printed with the recorder's end in "recorder_failure", and imp_run exits 1
/// (the recording asked for is incomplete).
void ExpectRunUnharmedByRecorderEnd(RunWithRecorder& r, const std::string& how) {
  const std::string run_log = r.WaitRunEnd();
  EXPECT_EQ(r.run->exit_status(), 1) << run_log;
  EXPECT_NE(run_log.find("recorder ended early (" + how + ")"), std::string::npos) << run_log;
  EXPECT_NE(run_log.find("the control run goes on without the recorder"), std::string::npos)
      << run_log;
  const Json j = LastJson(run_log);
  ASSERT_TRUE(j.is_object()) << run_log;
  EXPECT_EQ(j["received"], j["expected"]) << run_log;  // the whole task, every step
  EXPECT_NE(j.value("recorder_failure", "").find("recorder ended early (" + how), std::string::npos)
      << run_log;
  // In Diagnostics too: imp_run publishes it (component "recorder", mode fault), as its own
  // reader received it back.
  EXPECT_NE(j.value("observers_in_diagnostics", Json::object())
                .value("recorder", "")
                .find("observer failed: recorder ended early (" + how),
            std::string::npos)
      << run_log;
  EXPECT_NE(run_log.find("|xi|L2 [m]"), std::string::npos) << "no table: " << run_log;
  ExpectStoppedByTheStopSequence(r.logs, run_log);
}

/// The file a recorder left when it ended mid-run: `imp_mcap recover` rebuilds it into `fixed`
/// with at least every message of its complete chunks (`min_messages` or more).
void ExpectRecoverable(const std::string& file, const std::string& fixed,
                       std::size_t min_messages) {
  const std::size_t in_chunks = MessagesInCompleteChunks(file);
  EXPECT_GE(in_chunks, min_messages);
  const CommandResult recover = Execute(Bin("imp_mcap") + " recover " + file + " " + fixed);
  ASSERT_EQ(recover.status, 0) << recover.out;
  mcap::Reader reader(fixed);
  EXPECT_TRUE(reader.finalised());
  EXPECT_GE(reader.message_count(), in_chunks);
  const CommandResult check = NodeCheck(fixed, "--no-gaps --topics 11");  // no gap before the cut
  ASSERT_EQ(check.status, 0) << check.out;
  EXPECT_GE(Count(check.out, "messages"), static_cast<long long>(in_chunks));
  std::printf("recovered %zu messages (%zu in complete chunks): %s", reader.message_count(),
              in_chunks, check.out.c_str());
}

TEST(RecorderSignals, SigintMidRunLeavesAValidCompleteFile) {
  RunWithRecorder r("sigint", 164);
  r.Start();
  ASSERT_TRUE(r.WaitMidRun(600'000)) << ReadText(r.logs + "/pd_recorder.log");
  const pid_t recorder = r.RecorderPid();
  ASSERT_GT(recorder, 0);
  ASSERT_EQ(::kill(recorder, SIGINT), 0);
  // imp_run notices its recorder ended during the run, says how, and goes on.
  ExpectRunUnharmedByRecorderEnd(r, "exit status 0");
  mcap::Reader reader(r.file);  // valid and finalised: throws otherwise
  EXPECT_TRUE(reader.finalised());
  EXPECT_GT(reader.message_count(), 3000u);
  const CommandResult check = NodeCheck(r.file, "--no-gaps --topics 11");
  EXPECT_EQ(check.status, 0) << check.out;
  std::printf("%s", check.out.c_str());
  const std::string log = ReadText(r.logs + "/pd_recorder.log");
  EXPECT_NE(log.find("imp_record: total"), std::string::npos) << log;
}

TEST(RecorderSignals, SigkillMidRunIsRecoveredUpToTheLastCompleteChunk) {
  RunWithRecorder r("sigkill", 165);
  r.vendor = "fastdds";
  r.Start();
  ASSERT_TRUE(r.WaitCompleteMessages(3000)) << ReadText(r.logs + "/pd_recorder.log");
  const pid_t recorder = r.RecorderPid();
  ASSERT_GT(recorder, 0);
  ASSERT_EQ(::kill(recorder, SIGKILL), 0);
  ExpectRunUnharmedByRecorderEnd(r, "killed by signal 9");
  EXPECT_THROW(mcap::Reader{r.file}, Error) << "a killed recording should need recovery";
  const std::string fixed = Tmp("sigkill_recovered.mcap");
  ExpectRecoverable(r.file, fixed, 3000);
  const CommandResult info = Execute(Bin("imp_mcap") + " info " + fixed);
  EXPECT_EQ(info.status, 0) << info.out;
  EXPECT_NE(info.out.find("imp/controller_state"), std::string::npos) << info.out;
}

// Disk full: the recording goes to a 1 MiB tmpfs mounted for the test (without the right to
// mount: a 1 MiB file size limit on the run, RLIMIT_FSIZE, which the logs stay far below). The
// recorder's write beyond it fails mid-run; the control run is unharmed and the file written so
// far is recoverable.
TEST(RecorderSignals, DiskFullMidRunLeavesTheRunUnharmedAndTheFileRecoverable) {
  const std::string disk = Tmp("full_disk");
  Execute("mkdir -p " + disk);
  const bool mounted = Execute("mount -t tmpfs -o size=1m imp_full " + disk).status == 0;
  std::vector<std::string> wrapper;
  if (!mounted) wrapper = {"/usr/bin/prlimit", "--fsize=1048576", "--"};
  std::printf("disk full by %s\n", mounted ? "a 1 MiB tmpfs" : "RLIMIT_FSIZE 1 MiB");
  {
    RunWithRecorder r("full", 169, wrapper);
    if (mounted) r.file = disk + "/full.mcap";  // the recorder is started with it below
    r.Start();
    ExpectRunUnharmedByRecorderEnd(r, mounted ? "exit status 1" : "killed by signal 25");
    EXPECT_LE(FileSize(r.file), 1048576u);
    ExpectRecoverable(r.file, Tmp("full_recovered.mcap"), 1000);
  }
  if (mounted) {
    EXPECT_EQ(Execute("umount " + disk).status, 0);
  }
}

// The live view (imp_run --live), an observer like the recorder, killed by SIGKILL mid-run:
// the run goes on to its end and its stop order, the failure is in the log, the JSON
// ("live_failure") and in Diagnostics — published by imp_run and found in the recording made
// meanwhile — and imp_run exits 1. Lockstep, the 10 s task (about 3 s here).
TEST(Observers, LiveViewKilledMidRunLeavesTheRunUnharmedAndIsReported) {
  RunWithRecorder r("live_killed", 70, {}, {"--live", "--live-port", "0"});
  r.vendor = "cyclone";  // the recorder's kill above is Fast DDS's
  r.Start();
  ASSERT_TRUE(r.WaitMidRun(600'000)) << ReadText(r.logs + "/pd_recorder.log");
  const pid_t live = r.ChildPid("imp_live");
  ASSERT_GT(live, 0) << ReadText(r.logs + "/imp_run.log");
  ASSERT_EQ(::kill(live, SIGKILL), 0);
  const std::string run_log = r.WaitRunEnd();
  EXPECT_EQ(r.run->exit_status(), 1) << run_log;
  const std::string how = "live view ended during the run (killed by signal 9)";
  EXPECT_NE(run_log.find(how), std::string::npos) << run_log;
  EXPECT_NE(run_log.find("the control run goes on without the live view"), std::string::npos)
      << run_log;
  EXPECT_NE(run_log.find("imp_run: an observer failed: pd: " + how), std::string::npos) << run_log;
  const Json j = LastJson(run_log);
  ASSERT_TRUE(j.is_object()) << run_log;
  EXPECT_EQ(j["received"], j["expected"]) << run_log;
  EXPECT_NE(j.value("live_failure", "").find(how), std::string::npos) << run_log;
  EXPECT_EQ(j.count("recorder_failure") ? j["recorder_failure"].get<std::string>() : "?", "")
      << run_log;
  EXPECT_NE(j.value("observers_in_diagnostics", Json::object()).value("live", "").find(how),
            std::string::npos)
      << run_log;
  ExpectStoppedByTheStopSequence(r.logs, run_log);
  // Another process saw the Diagnostics: the recorder, on imp/diagnostics (the reason's bytes
  // are a CDR string inside the payload).
  mcap::Reader reader(r.file);
  std::uint16_t diagnostics = 0xffff;
  for (const auto& [id, channel] : reader.channels()) {
    if (channel.topic == "imp/diagnostics") diagnostics = id;
  }
  const std::string reported = "observer failed: " + how;
  std::size_t found = 0;
  mcap::Message m;
  while (reader.Next(&m)) {
    if (m.channel_id != diagnostics) continue;
    const std::string payload(m.data.begin(), m.data.end());
    found += payload.find(reported) != std::string::npos ? 1 : 0;
  }
  std::printf("Diagnostics reporting the live view's end in the recording: %zu\n", found);
  EXPECT_GE(found, 1u);
}

// --- wall clock: the recorder beside the real-time loop
// -------------------------------------------

TEST(RecorderWall, LostSamplesAreReportedAndDeadlineMissesPrinted) {
  const std::string file = Tmp("wall.mcap");
  std::remove(file.c_str());
  const std::string common =
      " --law pd --clock wall --json --logs " + LogDir("wall") + " --domain ";
  const CommandResult plain = Execute(Bin("imp_run") + common + "166");
  ASSERT_EQ(plain.status, 0) << plain.out;
  const CommandResult recorded = Execute(Bin("imp_run") + common + "167 --record " + file);
  ASSERT_EQ(recorded.status, 0) << recorded.out;
  // The figure (not an assertion: wall-clock misses depend on the machine's load).
  std::printf("wall mode deadline misses: without recorder %lld, with recorder %lld\n",
              Count(plain.out, "deadline_missed"), Count(recorded.out, "deadline_missed"));
  EXPECT_NE(recorded.out.find("imp_run: recorder: imp_record: total"), std::string::npos)
      << recorded.out;
  mcap::Reader reader(file);
  bool reported = false;
  for (const auto& [name, values] : reader.metadata()) {
    if (name != "lost_samples") continue;
    reported = values.count("total") == 1 && values.count("imp/joint_state") == 1;
    std::printf("recorder lost samples in wall mode: %s\n", values.at("total").c_str());
  }
  EXPECT_TRUE(reported) << "no lost_samples metadata with a total";
}

}  // namespace
}  // namespace imp
