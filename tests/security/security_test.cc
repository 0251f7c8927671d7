// DDS Security for real (docs/security.md): keys made by `imp_deploy keys` in a temporary folder,
// a secure lockstep run on each vendor equal to the in-process reproduction, plain participants
// (written on each vendor's own API) that see nothing of it, an identity without the permission
// to command the arm, and bad identities refused before any DDS entity exists.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>

#include "experiment/experiment.h"
#include "support/command.h"

namespace imp {
namespace {

using test::CommandResult;
using test::Execute;

const std::string kBin = IMP_BIN_DIR;

// The keys of one CA for the whole suite (made once: a few hundred ms of openssl per identity).
std::string Keys(const std::string& name, const std::string& options = "") {
  const std::string dir = ::testing::TempDir() + "/security_" + name;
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
  ExpectSameAsInProcess(ImpRun("--vendor " + vendor + " --law pd --security " + Keys("a"), domain),
                        "pd");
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

// The secure run beside an intruder `rogue_args` of imp_rogue (answering every JointState with
// a huge torque, stopped after 20 s at the latest); returns the rogue's result.
CommandResult SecureRunWithRogue(const std::string& vendor, const std::string& rogue_args,
                                 int domain) {
  CommandResult run;
  std::thread system(
      [&] { run = ImpRun("--vendor " + vendor + " --law pd --security " + Keys("a"), domain); });
  const CommandResult rogue =
      Execute("timeout -s TERM 20 " + kBin + "/imp_rogue --vendor " + vendor + " --domain " +
              std::to_string(domain) + " --kind huge --count 40 " + rogue_args);
  system.join();
  ExpectSameAsInProcess(run, "pd");  // the arm never saw the intruder
  return rogue;
}

// A valid identity without the permission (the recorder's: it may only subscribe): its own
// access control refuses to create the writer.
TEST(Permissions, AnIdentityWithoutPermissionCannotPublishJointCommand) {
  for (const char* vendor : {"fastdds", "cyclone"}) {
    SCOPED_TRACE(vendor);
    const CommandResult rogue =
        SecureRunWithRogue(vendor, "--security " + Keys("a") + "/recorder", 214);
    EXPECT_EQ(rogue.status, 1) << rogue.out;
    EXPECT_NE(rogue.out.find("imp/joint_command"), std::string::npos) << rogue.out;
  }
}

// A valid identity (the recorder's certificate) with permissions it signed itself (another
// permissions CA) that grant imp/joint_command: it creates its writer, but the system's
// participants refuse its permissions at the handshake, so it never even sees a JointState.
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
    const CommandResult rogue = SecureRunWithRogue(vendor, "--security " + dir, 215);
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

}  // namespace
}  // namespace imp
