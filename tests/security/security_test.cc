// DDS Security for real (docs/security.md): keys made by `imp_deploy keys` in a temporary folder,
// a secure lockstep run on each vendor equal to the in-process reproduction, plain participants
// (written on each vendor's own API) that see nothing of it, an identity without the permission
// to command the arm, bad identities refused before any DDS entity exists, a revoked identity
// refused by the running system, and a secure run recorded and replayed with the recorder's and
// imp_replay's own identities. DDS domains 93, 94, 208, 210-217, 228, 229 (each test its own:
// the tests of label "parallel" run side by side).

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "experiment/experiment.h"
#include "run/child_process.h"
#include "support/command.h"

namespace imp {
namespace {

using test::CommandResult;
using test::Execute;

const std::string kBin = IMP_BIN_DIR;

// The keys of one CA for the whole suite (made once: a few hundred ms of openssl per identity);
// `fresh`: made anew (a test that changes them).
// Keys older than the access table or the key maker (left by an earlier build in the shared
// temporary folder) are made anew too: their permissions may lack a topic granted since.
bool OlderThanTheirMakers(const std::string& cert) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto made = fs::last_write_time(cert, ec);
  if (ec) return true;
  for (const char* maker : {"/idl/contract.yaml", "/deploy/keys.py", "/deploy/imp_deploy"}) {
    const auto changed = fs::last_write_time(std::string(IMP_SOURCE_DIR) + maker, ec);
    if (!ec && changed > made) return true;
  }
  return false;
}

std::string Keys(const std::string& name, const std::string& options = "", bool fresh = false) {
  const std::string dir = ::testing::TempDir() + "/security_" + name;
  if (fresh || OlderThanTheirMakers(dir + "/operator/cert.pem")) Execute("rm -rf " + dir);
  if (!std::ifstream(dir + "/operator/cert.pem")) {
    const CommandResult r = Execute(std::string(IMP_DEPLOY) + " keys " + IMP_SOURCE_DIR +
                                    "/deploy/deployments/one_host.yaml " + dir + " " + options);
    EXPECT_EQ(r.status, 0) << r.out;
  }
  return dir;
}

// A copy of identity `identity` of key set `keys` in a fresh folder NAME, for spoiling.
std::string CopyIdentity(const std::string& keys, const std::string& identity,
                         const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/identity_" + name;
  Execute("rm -rf " + dir + " && cp -r " + keys + "/" + identity + " " + dir);
  return dir;
}

CommandResult ImpRun(const std::string& args, int domain) {
  return Execute(kBin + "/imp_run --json --logs " + ::testing::TempDir() + " --domain " +
                 std::to_string(domain) + " " + args);
}

double Number(const std::string& json, const std::string& key, int index = -1) {
  const double v = test::JsonNumber(json, key, index);
  if (std::isnan(v)) ADD_FAILURE() << "no " << key << " in " << json;
  return v;
}

// Refused participants that imp_run's own participant counted (run JSON).
double RefusedByImpRun(const CommandResult& run) {
  const std::vector<std::string> lines = test::JsonLines(run.out);
  return lines.empty() ? -1 : Number(lines.back(), "refused_participants");
}

// One law's run equals RunExperiment to the last bit (the scores printed with 17 digits).
void ExpectSameAsInProcess(const CommandResult& r, const std::string& law) {
  ASSERT_EQ(r.status, 0) << r.out;
  const std::vector<std::string> runs = test::JsonLines(r.out);
  ASSERT_EQ(runs.size(), 1u) << r.out;
  const RunMetrics m = RunExperiment(LoadSystemConfig(IMP_DEFAULT_CONFIG), ParseLaw(law));
  EXPECT_EQ(Number(runs[0], "received"), Number(runs[0], "expected"));
  EXPECT_EQ(Number(runs[0], "xi_L2_m"), m.xi_L2_m);
  EXPECT_EQ(Number(runs[0], "xi_dot_L2_m_s"), m.xi_dot_L2_m_s);
  EXPECT_EQ(Number(runs[0], "f_max_N"), m.f_max_N);
  EXPECT_EQ(Number(runs[0], "tau_peak_Nm", 0), m.tau_peak_Nm(0));
  EXPECT_EQ(Number(runs[0], "tau_peak_Nm", 1), m.tau_peak_Nm(1));
}

// Starts both plain probes for `seconds` in the background; their reports land in FILE.fastdds
// and FILE.cyclone.
std::string StartProbes(int domain, double seconds) {
  const std::string file = ::testing::TempDir() + "/probe_" + std::to_string(domain);
  std::remove((file + ".fastdds").c_str());
  std::remove((file + ".cyclone").c_str());
  for (const char* vendor : {"fastdds", "cyclone"}) {
    // In the background, its output not on Execute's pipe; renamed once complete.
    Execute("(" + std::string(IMP_PROBE_DIR) + "/plain_" + vendor + "_probe " +
            std::to_string(domain) + " " + std::to_string(seconds) + " > " + file + "." + vendor +
            ".tmp && mv " + file + "." + vendor + ".tmp " + file + "." + vendor +
            ") > /dev/null 2>&1 &");
  }
  return file;
}

// The probe's report once it has ended ("" if it did not within `timeout_s`).
std::string ProbeReport(const std::string& file, double timeout_s) {
  std::string text;
  test::WaitUntil(
      [&] {
        text = test::ReadText(file);
        return !text.empty();
      },
      std::chrono::milliseconds(static_cast<int>(timeout_s * 1000)));
  return text;
}

// Without security, the probes see the run (so that "nothing seen" below means something).
TEST(PlainProbes, SeeAnUnsecuredRun) {
  const std::string probes = StartProbes(210, 12);
  const CommandResult r = ImpRun("--vendor fastdds --law pd", 210);
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* vendor : {"fastdds", "cyclone"}) {
    const std::string report = ProbeReport(probes + "." + vendor, 20);
    SCOPED_TRACE(vendor);
    EXPECT_NE(report.find("\"matched_writers\":"), std::string::npos) << report;
    EXPECT_GE(Number(report, "matched_writers"), 1.0) << report;
    EXPECT_GE(Number(report, "matched_readers"), 1.0) << report;
    EXPECT_GT(Number(report, "samples"), 0.0) << report;
  }
}

// With security the same probes match nothing and receive nothing, and the run's numbers are
// those of the in-process reproduction to the last bit.
void ExpectSecureRunUnseen(const std::string& vendor, int domain) {
  const std::string probes = StartProbes(domain, 20);
  const CommandResult run =
      ImpRun("--vendor " + vendor + " --law pd --security " + Keys("a"), domain);
  ExpectSameAsInProcess(run, "pd");
  // Fast DDS reports the unauthenticated probes to imp_run's participant (refusals.h).
  if (vendor == "fastdds") {
    EXPECT_GE(RefusedByImpRun(run), 1.0) << run.out;
  }
  for (const char* probe : {"fastdds", "cyclone"}) {
    const std::string report = ProbeReport(probes + "." + probe, 30);
    SCOPED_TRACE(probe);
    ASSERT_NE(report.find("\"matched_writers\":"), std::string::npos) << report;
    EXPECT_EQ(Number(report, "matched_writers"), 0.0) << report;
    EXPECT_EQ(Number(report, "matched_readers"), 0.0) << report;
    EXPECT_EQ(Number(report, "samples"), 0.0) << report;
  }
}

TEST(SecureLockstep, FastDdsEqualsInProcessAndPlainParticipantsSeeNothing) {
  ExpectSecureRunUnseen("fastdds", 211);
}

TEST(SecureLockstep, CycloneEqualsInProcessAndPlainParticipantsSeeNothing) {
  ExpectSecureRunUnseen("cyclone", 212);
}

// `--protection sign` (periodic streams signed, commands encrypted): on each vendor the run
// completes with the in-process numbers (Fast DDS 2.9.1 verifies a signed payload only if its
// length is a multiple of 4, which the transport's padding ensures: docs/security.md).
TEST(SecureLockstep, SignedStreamsEqualInProcessOnBothVendors) {
  const std::string keys = Keys("sign", "--protection sign");
  for (const char* vendor : {"fastdds", "cyclone"}) {
    SCOPED_TRACE(vendor);
    ExpectSameAsInProcess(
        ImpRun(std::string("--vendor ") + vendor + " --law pd --security " + keys, 208), "pd");
  }
}

// What imp_run and an imp_rogue beside it printed.
struct RunAndRogue {
  CommandResult run, rogue;
};

// The secure run (keys `keys`) beside an intruder `rogue_args` of imp_rogue (by default
// answering every JointState with a huge torque), stopped after 20 s at the latest; the run's
// numbers are the in-process ones.
RunAndRogue SecureRunWithRogue(const std::string& vendor, const std::string& rogue_args, int domain,
                               const std::string& keys = Keys("a")) {
  RunAndRogue r;
  std::thread system(
      [&] { r.run = ImpRun("--vendor " + vendor + " --law pd --security " + keys, domain); });
  r.rogue = Execute("timeout -s TERM 20 " + kBin + "/imp_rogue --vendor " + vendor + " --domain " +
                    std::to_string(domain) + " --kind huge --count 40 " + rogue_args);
  system.join();
  ExpectSameAsInProcess(r.run, "pd");  // the arm never saw the intruder
  return r;
}

// A valid identity without the permission (the recorder's: it may only subscribe): its own
// access control refuses to create the writer.
TEST(Permissions, AnIdentityWithoutPermissionCannotPublishJointCommand) {
  for (const char* vendor : {"fastdds", "cyclone"}) {
    SCOPED_TRACE(vendor);
    const CommandResult rogue =
        SecureRunWithRogue(vendor, "--security " + Keys("a") + "/recorder", 214).rogue;
    EXPECT_EQ(rogue.status, 1) << rogue.out;
    EXPECT_NE(rogue.out.find("imp/joint_command"), std::string::npos) << rogue.out;
  }
}

// A valid identity (the recorder's certificate) with permissions it signed itself (another
// permissions CA) that grant imp/joint_command: it creates its writer, but the system's
// participants refuse its permissions at the handshake, so it never even sees a JointState.
// (Neither vendor reports this refusal to the application: docs/security.md.)
TEST(Permissions, SelfSignedPermissionsAreRefusedAtMatchTime) {
  const std::string dir = CopyIdentity(Keys("a"), "recorder", "forged");
  const std::string other = Keys("b") + "/ca";
  Execute(
      "sed 's|<allow_rule>|<allow_rule><domains><id_range><min>0</min><max>230</max>"
      "</id_range></domains><publish><topics><topic>imp/joint_command</topic></topics>"
      "</publish></allow_rule><allow_rule>|' " +
      dir + "/permissions.xml > " + dir + "/forged.xml && openssl smime -sign -text -in " + dir +
      "/forged.xml -out " + dir + "/permissions.p7s -signer " + other +
      "/permissions_ca.pem -inkey " + other + "/permissions_ca.key && cp " + other +
      "/permissions_ca.pem " + other + "/governance.p7s " + dir);
  for (const char* vendor : {"fastdds", "cyclone"}) {
    SCOPED_TRACE(vendor);
    const RunAndRogue r = SecureRunWithRogue(vendor, "--security " + dir, 215);
    const CommandResult& rogue = r.rogue;
    EXPECT_EQ(rogue.status, 124) << rogue.out;  // still waiting when `timeout` stopped it
    ASSERT_EQ(test::JsonLines(rogue.out).size(), 1u) << rogue.out;
    EXPECT_EQ(Number(test::JsonLines(rogue.out)[0], "sent"), 0.0) << rogue.out;
    // joint_io's log names the refusal, in its vendor's words.
    const std::string log = test::ReadText(::testing::TempDir() + "/pd_joint_io.log");
    EXPECT_NE(log.find(vendor == std::string("fastdds") ? "PermissionsCA differs"
                                                        : "permissions from plugin"),
              std::string::npos)
        << log;
  }
}

// Every byte tcpdump saw on lo during one lockstep run of `args` (the test runs in its own
// network namespace, so this is the run's traffic alone).
std::string CapturedRun(const std::string& args, int domain) {
  const std::string pcap = ::testing::TempDir() + "/capture_" + std::to_string(domain) + ".pcap";
  std::remove(pcap.c_str());
  Execute("tcpdump -i lo -U -s 0 -w " + pcap + " udp > " + pcap + ".log 2>&1 & echo $! > " + pcap +
          ".pid");
  // tcpdump prints "listening on" once its socket is open.
  EXPECT_TRUE(test::WaitUntil(
      [&] { return test::ReadText(pcap + ".log").find("listening on") != std::string::npos; },
      std::chrono::seconds(10)));
  const CommandResult r = ImpRun("--vendor cyclone --law pd " + args, domain);
  EXPECT_EQ(r.status, 0) << r.out;
  Execute("kill $(cat " + pcap + ".pid)");
  test::WaitUntil(
      [&] { return test::ReadText(pcap + ".log").find("packets captured") != std::string::npos; },
      std::chrono::seconds(10));
  return test::ReadText(pcap);
}

// JointState.t_s of step k (the plant's k * h, the same double in every payload that carries it).
bool HoldsTimeOfStep(const std::string& capture, int k) {
  const double t = static_cast<double>(k) * 0.0025;
  char bytes[sizeof t];
  std::memcpy(bytes, &t, sizeof t);  // CDR little endian, as this machine
  return capture.find(std::string(bytes, sizeof t)) != std::string::npos;
}

// The known values (the stamps of three steps) are in a plain run's capture and in none of an
// encrypted run's.
TEST(Capture, EncryptedRunCarriesNoPlaintextPayload) {
  const std::string plain = CapturedRun("", 216);
  const std::string secure = CapturedRun("--security " + Keys("a"), 217);
  ASSERT_GT(secure.size(), 100000u);  // the run's traffic was captured
  for (const int k : {1234, 2345, 3456}) {
    SCOPED_TRACE(k);
    EXPECT_TRUE(HoldsTimeOfStep(plain, k));
    EXPECT_FALSE(HoldsTimeOfStep(secure, k));
  }
}

// A system process started with a bad identity exits 2 naming the file and the fault, before
// it creates any DDS entity (no "DDS error", no participant).
void ExpectRefused(const std::string& folder, const std::string& file, const std::string& why) {
  for (const char* vendor : {"fastdds", "cyclone"}) {
    const CommandResult r =
        Execute(kBin + "/imp_joint_io --vendor " + vendor + " --domain 213 --security " + folder);
    SCOPED_TRACE(vendor);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find(folder + "/" + file), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(why), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("DDS error"), std::string::npos) << r.out;
  }
}

TEST(BadIdentity, ExpiredCertificateIsRefused) {
  const std::string old = Keys("expired", "--not-before 2020-01-01 --not-after 2021-01-01");
  ExpectRefused(old + "/joint_io", "cert.pem", "certificate has expired");
}

TEST(BadIdentity, CertificateOfAnotherCaIsRefused) {
  const std::string dir = CopyIdentity(Keys("a"), "joint_io", "other_ca");
  Execute("cp " + Keys("b") + "/joint_io/cert.pem " + Keys("b") + "/joint_io/key.pem " + dir);
  ExpectRefused(dir, "cert.pem", "unable to get local issuer certificate");
}

TEST(BadIdentity, TamperedPermissionsAreRefused) {
  const std::string dir = CopyIdentity(Keys("a"), "joint_io", "tampered");
  // joint_io granting itself the controller's topic: the signed text no longer matches.
  Execute("sed -i 's|<topic>imp/joint_state</topic>|<topic>imp/joint_command</topic>|' " + dir +
          "/permissions.p7s");
  ASSERT_EQ(test::ReadText(dir + "/permissions.p7s").find("<topic>imp/joint_state</topic>"),
            std::string::npos);
  ExpectRefused(dir, "permissions.p7s", "signature does not verify");
}

TEST(BadIdentity, ImpRunWithABadOperatorIdentityStartsNothing) {
  const std::string keys = ::testing::TempDir() + "/keys_bad_operator";
  Execute("rm -rf " + keys + " && cp -r " + Keys("a") + " " + keys + " && cp " + Keys("b") +
          "/operator/cert.pem " + keys + "/operator/");
  const CommandResult r = ImpRun("--law pd --security " + keys, 213);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(keys + "/operator/cert.pem"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("started"), std::string::npos) << r.out;
}

// A revoked identity (imp_deploy revoke: the CA's revocation list in every folder) is refused:
// its own folder no longer starts a process (exit 2, before DDS), and a copy taken before the
// revocation (a stolen key, without the new list) is refused by the running system on both
// vendors, while a valid identity beside it (imp_bridge's, which may read everything) sees the
// run. About 35 s.
TEST(Revocation, ARevokedIdentityIsRefused) {
  const std::string keys = Keys("revoked", "", true);
  const std::string stolen = CopyIdentity(keys, "recorder", "stolen");
  const CommandResult revoke = Execute(std::string(IMP_DEPLOY) + " revoke " + keys + " recorder");
  ASSERT_EQ(revoke.status, 0) << revoke.out;
  ExpectRefused(keys + "/recorder", "cert.pem", "certificate revoked");
  for (const char* vendor : {"fastdds", "cyclone"}) {
    SCOPED_TRACE(vendor);
    CommandResult valid;
    std::thread watcher([&] {
      valid = Execute("timeout -s TERM 40 " + kBin + "/imp_rogue --vendor " + vendor +
                      " --domain 228 --kind watch --security " + keys + "/bridge");
    });
    const RunAndRogue r =
        SecureRunWithRogue(vendor, "--kind watch --security " + stolen, 228, keys);
    watcher.join();
    EXPECT_EQ(r.rogue.status, 124) << r.rogue.out;  // never saw a JointState
    ASSERT_EQ(test::JsonLines(r.rogue.out).size(), 1u) << r.rogue.out;
    EXPECT_EQ(Number(test::JsonLines(r.rogue.out)[0], "tau_max_Nm", 0), 0.0) << r.rogue.out;
    // It saw the whole run (whether it noticed the end before `timeout` does not matter here).
    ASSERT_EQ(test::JsonLines(valid.out).size(), 1u) << valid.out;
    EXPECT_GT(Number(test::JsonLines(valid.out)[0], "tau_max_Nm", 0), 1.0) << valid.out;
    if (vendor == std::string("fastdds")) {
      EXPECT_GE(RefusedByImpRun(r.run), 1.0) << r.run.out;
    }
  }
}

// The folder of the secure recording (made once by SecureRecording.*) and its JointCommands. A
// function, not a constant: TempDir() is this test process's own folder only once main has set
// TEST_TMPDIR (a constant made before main was /tmp/secure_recording, shared with every other
// test process, and SecureBridge.* once replayed SecureRecording.*'s file while it was written).
std::string RecordingDir() { return ::testing::TempDir() + "/secure_recording"; }

// imp_replay (identity `replay`, Fast DDS, on `domain`) of the secure recording's sensor and
// setpoint streams, paced by the answers of a fresh controller and compared with the recorded
// JointCommands: every one of the 4000 must come back bit for bit.
void ExpectReplayReproducesTheRecording(int domain) {
  const CommandResult replay = Execute(
      kBin + "/imp_replay --domain " + std::to_string(domain) + " --security " + Keys("a") +
      "/replay --input " + RecordingDir() +
      "/secure.mcap --allow imp/joint_state,imp/wrench,imp/cartesian_setpoint --lockstep --arm "
      "--compare");
  EXPECT_EQ(replay.status, 0) << replay.out;
  EXPECT_NE(replay.out.find("compared 4000 JointCommands: 4000 identical, 0 never answered"),
            std::string::npos)
      << replay.out;
}

// A fresh secure lockstep PD controller of `vendor` on `domain`.
std::unique_ptr<tools::ChildProcess> SecureController(const std::string& vendor, int domain) {
  return std::make_unique<tools::ChildProcess>(
      "controller",
      std::vector<std::string>{kBin + "/imp_impedance_controller", "--vendor", vendor, "--clock",
                               "lockstep", "--law", "pd", "--domain", std::to_string(domain),
                               "--security", Keys("a") + "/impedance_controller"},
      RecordingDir() + "/controller_" + vendor + ".log");
}

// A secure run recorded by imp_run --record (the recorder with its own, read-only identity) is
// complete (every stream, no gap) and readable by @mcap/core and imp_mcap, while an imp_record
// without keys beside it records nothing; replayed by imp_replay with its own identity into a
// fresh secure controller, every recorded JointCommand comes back bit for bit. About 30 s.
TEST(SecureRecording, IsCompleteAndReplaysWhileAnUnkeyedRecorderGetsNothing) {
  using namespace std::chrono_literals;
  const std::string dir = RecordingDir();
  Execute("rm -rf " + dir + " && mkdir -p " + dir);
  tools::ChildProcess plain(
      "imp_record", {kBin + "/imp_record", "--domain", "229", "--output", dir + "/plain.mcap"},
      dir + "/plain.log");
  // Its readers exist (it will never be "ready": it matches nothing).
  ASSERT_TRUE(test::WaitUntil(
      [&] {
        return test::ReadText(dir + "/plain.log").find("recording 11 topics") != std::string::npos;
      },
      30s))
      << plain.LogTail(10);
  ExpectSameAsInProcess(
      ImpRun("--law pd --security " + Keys("a") + " --record " + dir + "/secure.mcap", 229), "pd");
  EXPECT_EQ(plain.Stop(SIGINT, 30s), 0) << plain.LogTail(10);
  EXPECT_EQ(test::ReadText(dir + "/plain.log").find("ready:"), std::string::npos)
      << plain.LogTail(10);

  // 4000 steps of 2.5 ms, 11 topics, no gap: the decrypted CDR, as in an unsecured recording.
  const CommandResult check =
      Execute(std::string(IMP_NODE) + " " + IMP_INTEROP_DIR + "/check_recording.js " + dir +
              "/secure.mcap --no-gaps --min-messages 36000 --topics 11 --steps 4000");
  EXPECT_EQ(check.status, 0) << check.out;
  const CommandResult info = Execute(kBin + "/imp_mcap info " + dir + "/secure.mcap");
  EXPECT_EQ(info.status, 0) << info.out;
  EXPECT_NE(info.out.find("channels:  11"), std::string::npos) << info.out;
  const CommandResult nothing = Execute(kBin + "/imp_mcap info " + dir + "/plain.mcap");
  EXPECT_EQ(nothing.status, 0) << nothing.out;
  EXPECT_NE(nothing.out.find("messages:  0 in"), std::string::npos) << nothing.out;

  const auto controller = SecureController("fastdds", 229);
  ExpectReplayReproducesTheRecording(229);
  EXPECT_EQ(controller->Stop(SIGINT, 30s), 0) << controller->LogTail(10);
}

// Why `imp_deploy check` refuses a secure deployment with the discovery server (docs/security.md,
// "Discovery server"), measured on Fast DDS's own API (tests/security/secure_ds_probe.cc, valid
// identities of one key set): the controller's and joint_io's identities on imp/joint_command
// authenticate each other and match with simple discovery, and the same two participants
// without security match as clients of a discovery server (the controls); but as clients of a
// secure Fast DDS 2.9 discovery server (given the GUID prefix that security derived from the
// server's certificate, not the standard one) none authenticates anyone and nothing matches.
// Fails, usefully, once the installed Fast DDS has a secure discovery server (2.10 and later).
// Domains 132..134; about 17 s.
TEST(SecureDiscoveryServer, FastDdsClientsNeverAuthenticate) {
  using namespace std::chrono_literals;
  const std::string probe = std::string(IMP_PROBE_DIR) + "/secure_ds_probe";
  const std::string keys = Keys("a");
  // joint_io's reader in the background, the controller's writer in the foreground; with
  // `secure` false both without security.
  const auto pair = [&](const std::string& mode, bool secure, int domain, double seconds,
                        const std::string& prefix) {
    const std::string tail = " " + std::to_string(domain) + " " + std::to_string(seconds) + " " +
                             std::to_string(11700 + domain) + " ";
    const std::string reader = secure ? keys + "/joint_io" : "-";
    const std::string writer = secure ? keys + "/impedance_controller" : "-";
    return test::JsonLines(Execute("(" + probe + " " + mode + " " + reader + tail + "reader " +
                                   prefix + " & " + probe + " " + mode + " " + writer + tail +
                                   "writer " + prefix + "; wait) 2>/dev/null")
                               .out);
  };
  // A discovery server on loopback port 11700 + domain (its GUID prefix in `prefix`).
  const auto start_server = [&](bool secure, int domain, std::string* prefix) {
    const std::string log = ::testing::TempDir() + "/secure_ds_server_" + std::to_string(domain);
    auto server = std::make_unique<tools::ChildProcess>(
        "secure_ds_probe",
        std::vector<std::string>{probe, "server", secure ? keys + "/bridge" : "-",
                                 std::to_string(domain), "30", std::to_string(11700 + domain)},
        log);
    EXPECT_TRUE(test::WaitUntil(
        [&] {
          const std::string text = test::ReadText(log);
          const auto end = text.find('\n');
          if (end != std::string::npos) *prefix = text.substr(0, end);
          return end != std::string::npos;
        },
        10s))
        << server->LogTail(10);
    return server;
  };
  const auto expect_matched = [](const std::vector<std::string>& reports, bool authorized) {
    ASSERT_EQ(reports.size(), 2u);
    for (const std::string& r : reports) {
      if (authorized) {
        EXPECT_GE(Number(r, "authorized"), 1.0) << r;
      }
      EXPECT_GE(Number(r, "matched"), 1.0) << r;
    }
  };
  const std::vector<std::string> simple = pair("simple", true, 132, 4, "");
  expect_matched(simple, true);

  std::string plain_prefix;
  auto plain_server = start_server(false, 134, &plain_prefix);
  EXPECT_EQ(plain_prefix, "44.53.00.5f.45.50.52.4f.53.49.4d.41");  // server id 0's standard one
  const std::vector<std::string> plain = pair("client", false, 134, 4, plain_prefix);
  expect_matched(plain, false);
  plain_server->Stop(SIGTERM, 10s);  // it only served

  std::string prefix;
  auto server = start_server(true, 133, &prefix);
  EXPECT_NE(prefix, plain_prefix);  // derived from the server's certificate by DDS Security
  const std::vector<std::string> secure = pair("client", true, 133, 8, prefix);
  ASSERT_EQ(secure.size(), 2u);
  for (const std::string& r : secure) {
    EXPECT_EQ(Number(r, "authorized"), 0.0) << r;
    EXPECT_EQ(Number(r, "matched"), 0.0) << r;
  }
  server->Stop(SIGTERM, 10s);
  std::printf(
      "secure discovery server (prefix %s): clients %s / %s; plain discovery server: %s / %s; "
      "secure simple discovery: %s / %s\n",
      prefix.c_str(), secure[0].c_str(), secure[1].c_str(), plain[0].c_str(), plain[1].c_str(),
      simple[0].c_str(), simple[1].c_str());
}

// imp_bridge with its own identity joins two secure domains of different vendors (each side
// talks only to its own vendor, so the mixed-vendor handshake never happens): the recording
// comes back bit for bit. Uses SecureRecording.*'s recording, made here if absent (as it is when
// each test process has a TempDir of its own). About 30 s.
TEST(SecureBridge, ReplaysIntoACycloneControllerBehindTheBridge) {
  using namespace std::chrono_literals;
  if (!std::ifstream(RecordingDir() + "/secure.mcap")) {  // SecureRecording.* did not run
    Execute("mkdir -p " + RecordingDir());
    ExpectSameAsInProcess(
        ImpRun("--law pd --security " + Keys("a") + " --record " + RecordingDir() + "/secure.mcap",
               93),
        "pd");
  }
  tools::ChildProcess bridge(
      "imp_bridge",
      {kBin + "/imp_bridge", "--vendor", "fastdds", "--domain", "93", "--clock", "lockstep",
       "--security", Keys("a") + "/bridge", "--b-vendor", "cyclone", "--b-domain", "94",
       "--b-sources", "impedance_controller"},
      RecordingDir() + "/bridge.log");
  ASSERT_TRUE(test::WaitUntil(
      [&] {
        return test::ReadText(RecordingDir() + "/bridge.log").find("ready") != std::string::npos;
      },
      30s))
      << bridge.LogTail(10);
  const auto controller = SecureController("cyclone", 94);
  ExpectReplayReproducesTheRecording(93);
  EXPECT_EQ(controller->Stop(SIGINT, 30s), 0) << controller->LogTail(10);
  EXPECT_EQ(bridge.Stop(SIGINT, 30s), 0) << bridge.LogTail(10);
}

}  // namespace
}  // namespace imp
