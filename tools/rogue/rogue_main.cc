// imp_rogue: fault injection — a rogue publisher on imp/joint_command. Once the system is
// running it answers JointStates with bad commands (NaN, huge torques, old stamps, a repeated
// sequence number, or a step to Table 1's limits that is valid in every other respect: a
// second answer beside the controller's), then reports what joint_io made of them, the largest
// torque and torque rate the plant actually received and how far the arm moved, as one JSON
// line. `--kind watch` sends nothing and reports the same (the system's own torques).
//
// Subscribes  imp/joint_state, imp/diagnostics, sim/plant_truth.
// Publishes   imp/joint_command (periodic QoS of the wall clock).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>

#include "imp/cli/app.h"
#include "imp/cli/checks.h"
#include "imp/cli/data_dir.h"
#include "imp/contract/qos_profile.h"
#include "imp/contract/topics.h"
#include "imp/error.h"
#include "imp/transport/transport.h"
#include "rogue/rogue_report.h"
#include "runtime/cli.h"
#include "runtime/stop_signal.h"
#include "wire/convert.h"
#include "wire/inbound.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;
namespace tp = imp::transport;

constexpr const char* kDescription =
    "imp_rogue: a rogue publisher of bad JointCommands (fault injection); prints what joint_io\n"
    "made of them as one JSON line.";

}  // namespace

int main(int argc, char** argv) {
  runtime::StopSignal stop;
  std::string kind, source = "impedance_controller", vendor = "fastdds";
  std::string qos_path = cli::DataPath("deploy/config/qos.yaml");
  int domain = -1, count = 40;
  const auto app = cli::MakeApp("imp_rogue", kDescription);
  app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app->add_option("--domain", domain, "DDS domain id (required)")->check(runtime::IntIn(0, 230));
  app->add_option("--kind", kind, "nan, huge, old, repeat, step or watch (required)");
  app->add_option("--count", count, "bad commands to send (default 40)")
      ->check(runtime::IntIn(1, 1000000));
  app->add_option("--source", source,
                  "header.source to claim (default impedance_controller: a spoofing rogue)");
  app->add_option("--vendor", vendor, "fastdds or cyclone (default fastdds)")
      ->check(cli::ParsedBy(
          [](const std::string& v) {
            try {
              tp::ParseVendor(v);
            } catch (const tp::TransportError&) {
              throw Error("unknown vendor '" + v + "' (expected fastdds or cyclone)");
            }
          },
          "NAME"));
  app->add_option("--qos", qos_path, "QoS file (default deploy/config/qos.yaml)");
  std::string clock = "wall";
  app->add_option("--clock", clock, "the run's clock: wall (default) or lockstep (its QoS)")
      ->check(CLI::IsMember({"wall", "lockstep"}));
  std::string security;
  app->add_option("--security", security,
                  "DDS Security with the identity in DIR (an intruder holding some identity)")
      ->type_name("DIR");
  const int parsed = cli::Parse(*app, argc, argv);
  if (parsed >= 0) return parsed;
  if (domain < 0) return cli::UsageError("imp_rogue", "--domain is required");
  if (kind != "nan" && kind != "huge" && kind != "old" && kind != "repeat" && kind != "step" &&
      kind != "watch") {
    return cli::UsageError(
        "imp_rogue", "--kind: expected nan, huge, old, repeat, step or watch, got '" + kind + "'");
  }
  // The QoS file is checked before any DDS entity exists: an error exits with 2.
  contract::QosProfile qos;
  try {
    qos = contract::LoadQosProfile(
        qos_path, clock == "wall" ? contract::ClockMode::kWall : contract::ClockMode::kLockstep,
        0.0025);
  } catch (const Error& e) {
    std::fprintf(stderr, "imp_rogue: %s\n", e.what());
    return cli::kExitUsage;
  }
  try {
    tp::ParticipantConfig pc;
    pc.vendor = tp::ParseVendor(vendor);
    pc.domain_id = domain;
    pc.name = "imp_rogue";
    pc.security_folder = security;
    auto participant = tp::CreateParticipant(pc);
    std::mutex mutex;
    rogue::RogueOutcome outcome;  // what the JSON line reports
    outcome.kind = kind;
    std::uint64_t& sent = outcome.sent;
    double last_t = NAN, last_tau[2] = {0, 0}, x0[2] = {NAN, NAN};
    std::uint64_t seen = 0, first_seq = 0;
    std::chrono::steady_clock::time_point last_state;  // the newest JointState's arrival
    const auto started = std::chrono::steady_clock::now();
    const bool watch = kind == "watch";  // no writer: the system alone
    std::optional<tp::Writer<msg::JointCommand>> writer;
    if (!watch) {
      writer.emplace(
          participant->CreateWriter<msg::JointCommand>(contract::kJointCommand, qos.periodic));
    }
    auto diagnostics = participant->CreateReader<msg::Diagnostics>(
        contract::kDiagnostics, qos.diagnostics, [&](const msg::Diagnostics& d) {
          if (!wire::ValidDiagnostics(d)) return;  // malformed (another rogue): never used
          std::lock_guard<std::mutex> lock(mutex);
          if (d.component == "joint_io") outcome.joint_io = d;
        });
    auto truth = participant->CreateReader<msg::PlantTruth>(
        contract::kPlantTruth, qos.state, [&](const msg::PlantTruth& t) {
          std::lock_guard<std::mutex> lock(mutex);
          for (int i = 0; i < 2; ++i) {
            outcome.tau_max_Nm[i] = std::max(outcome.tau_max_Nm[i], std::abs(t.tau_Nm[i]));
            // |Δτ|/Δt between truth samples once the rogue sends (a lost sample only
            // lengthens Δt).
            if (first_seq != 0 && t.t_s > last_t)
              outcome.tau_rate_max_Nm_s[i] =
                  std::max(outcome.tau_rate_max_Nm_s[i],
                           std::abs(t.tau_Nm[i] - last_tau[i]) / (t.t_s - last_t));
            last_tau[i] = t.tau_Nm[i];
          }
          last_t = t.t_s;
          if (first_seq == 0) return;
          if (std::isnan(x0[0])) std::copy(t.x_m.begin(), t.x_m.end(), x0);
          outcome.ee_drop_m = std::max(outcome.ee_drop_m, x0[1] - t.x_m[1]);
          outcome.ee_shift_m =
              std::max(outcome.ee_shift_m, std::hypot(t.x_m[0] - x0[0], t.x_m[1] - x0[1]));
        });
    auto states = participant->CreateReader<msg::JointState>(
        contract::kJointState, qos.periodic, [&](const msg::JointState& js) {
          std::lock_guard<std::mutex> lock(mutex);
          last_state = std::chrono::steady_clock::now();
          if (++seen < 400 || sent >= static_cast<std::uint64_t>(count)) return;  // let it run 1 s
          if (first_seq == 0) first_seq = js.header.seq;
          msg::JointCommand c;
          c.header = wire::MakeHeader(js.header.seq, js.header.stamp_ns, source);
          c.answered_seq = js.header.seq;
          c.answered_stamp_ns = js.header.stamp_ns;
          c.tau_Nm = {1.0, 0.1};
          if (kind == "nan") c.tau_Nm = {NAN, 0.0};
          if (kind == "huge") c.tau_Nm = {1e6, -1e6};
          if (kind == "old") c.answered_stamp_ns = js.header.stamp_ns - 50'000'000;  // 50 ms old
          if (kind == "repeat") c.answered_seq = first_seq;                          // and again
          if (kind == "step") c.tau_Nm = {-150.0, -15.0};  // Table 1: a valid second answer
          if (writer) writer->Write(c);
          ++sent;
        });
    while (!stop.requested()) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (sent >= static_cast<std::uint64_t>(count)) break;
        // The run ended before `count` JointStates (2 s without one): report what was seen.
        if (seen > 0 && std::chrono::steady_clock::now() - last_state > 2s) break;
        if (seen == 0 && std::chrono::steady_clock::now() - started > 60s) {
          std::fprintf(stderr, "imp_rogue: no JointState on domain %d within 60 s\n", domain);
          return cli::kExitFailure;
        }
      }
      stop.WaitFor(50ms);
    }
    stop.WaitFor(1s);  // joint_io publishes Diagnostics at 2 Hz and on every mode change
    std::lock_guard<std::mutex> lock(mutex);
    std::printf("%s\n", DumpJson(rogue::RogueReportJson(outcome)).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "imp_rogue: %s\n", e.what());
    return cli::kExitFailure;
  }
  return 0;
}
