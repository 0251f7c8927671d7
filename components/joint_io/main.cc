// imp_joint_io: owns the control clock. Each period it samples the encoders, publishes
// JointState, waits (within the period) for the JointCommand answering it, saturates it to
// Table 1, limits its rate (joint_io.safety.max_torque_rate_Nm_s) and applies it to the
// amplifiers; JointIoCycle decides, this shell moves the values.
//
// Subscribes  imp/joint_command (JointCommand, periodic QoS).
// Publishes   imp/joint_state (JointState, periodic QoS), imp/diagnostics (with loop latency
//             JointState → JointCommand measured on this process's own clock).
// Device      joint_io.device through the C ABI of joint_device_abi.h: the simulated plant
//             (sim/plant_joints, sim/actuator_command; the default) or a plug-in, loaded and
//             self-checked before any DDS entity exists (refused: exit 2). A non-finite or
//             absurd encoder sample is refused (counted, last torque held); a sample with a
//             device fault (e-stop, amplifier, encoder) is the safe stop at once, and a re-arm
//             after it first resets the device's faults (Enable) and is refused while the
//             samples still report one; wall: no new sample for safety.device_lost_periods is
//             a lost encoder stream (safe stop at once, no JointState on frozen positions);
//             lockstep: no new sample within the periodic stream's lease (10 s) of wall time
//             after a torque, before the task's last sample, is the same (the plant killed:
//             no wait for ever).
// Lockstep: one cycle per plant sample, waiting however long the controller takes. Wall:
// clock_nanosleep ticks at timing.h_s; the controller has 80 % of the period to answer.

#include <cmath>
#include <memory>

#include "joint_io/answer_book.h"
#include "joint_io/device_plugin.h"
#include "joint_io/joint_io_cycle.h"
#include "joint_io/joint_io_messages.h"
#include "joint_io/plant_device.h"
#include "joint_io/process_config.h"
#include "runtime/cycle_driver.h"
#include "wire/convert.h"

namespace {

using namespace imp;
using namespace std::chrono_literals;
namespace tp = imp::transport;

constexpr const char* kUsage =
    "imp_joint_io: encoder sampling, velocity by differentiation, torque saturation (Table 1).";
constexpr auto kPoll = 100ms;  // how late a stop may be noticed while waiting
// Lockstep: after the first answer, how long a writer that answered recently is waited for (a
// second answer is a conflict); wall mode waits until the answer deadline at most.
constexpr std::uint64_t kLockstepGraceNs = 50'000'000;

BookedAnswer Booked(const msg::JointCommand& c, const tp::SampleOrigin& origin) {
  BookedAnswer a;
  a.writer = origin.writer.bytes;
  a.answered_seq = c.answered_seq;
  a.answered_stamp_ns = c.answered_stamp_ns;
  a.tau_Nm = Vec2(c.tau_Nm[0], c.tau_Nm[1]);
  a.source = c.header.source;
  return a;
}

std::string WriterName(const WriterId& id) { return tp::ToString(tp::Guid{id}); }

// Every JointCommand writer by GUID when there are more than the controller's one.
std::string CommandWriters(const tp::ReaderStatus& s) {
  if (s.matched_writers <= 1) return "";
  std::string text;
  for (int i = 0; i < s.listed_writers; ++i) {
    text += (i > 0 ? " " : "") + tp::ToString(s.writers[i].guid);
  }
  if (s.matched_writers > s.listed_writers)
    text += " +" + std::to_string(s.matched_writers - s.listed_writers);
  return text;
}

// The configuration with the plug-in device, if one is configured, opened and self-checked.
struct JointIoSetup {
  JointIoProcessConfig config;
  std::shared_ptr<JointDevice> plugin_device;
};

void LogLine(void* name, const char* line) {
  runtime::Log(*static_cast<const std::string*>(name), line);
}

int Run(runtime::ProcessContext& ctx, const JointIoSetup& setup) {
  const JointIoProcessConfig& config = setup.config;
  const PlantDeviceContext plant{ctx.participant.get(), &ctx.qos, ctx.name, ctx.options.observers};
  const ImpJointDeviceHost host{const_cast<PlantDeviceContext*>(&plant), LogLine, &ctx.name};
  const std::shared_ptr<JointDevice> device =
      setup.plugin_device ? setup.plugin_device
                          : std::make_shared<JointDevice>(PlantDeviceApi(), host, DeviceParams{});
  runtime::Notifier notifier;
  AnswerBook book;  // every JointCommand with its writer, under notifier's lock
  auto commands = ctx.participant->CreateReaderWithOrigin<msg::JointCommand>(
      contract::kJointCommand, ctx.qos.periodic,
      [&](const msg::JointCommand& c, const tp::SampleOrigin& origin) {
        const BookedAnswer a = Booked(c, origin);
        notifier.Update([&] { book.Record(a); });
      });
  auto state_writer =
      ctx.participant->CreateWriter<msg::JointState>(contract::kJointState, ctx.qos.periodic);
  runtime::Component component(
      ctx, {{device->Describe(), [&] { return device->Ready(); }},
            runtime::ReadersMatched(ctx, "JointState readers (controller, trajectory_generator)",
                                    state_writer, 2),
            {"JointCommand writer (controller)", [&] { return commands.MatchedWriters() >= 1; }}});
  std::string writers_reported;
  component.SetStatusPoll([&](runtime::ComponentCounters* c) {
    const tp::ReaderStatus s = commands.Status();
    c->deadline_missed = s.requested_deadline_missed + state_writer.OfferedDeadlineMissed() +
                         device->TransportMissed();
    c->liveliness_lost = s.liveliness_lost;
    // A second writer on imp/joint_command is named as soon as it matches (the contract has
    // one: the controller); its answers are judged by the AnswerBook.
    const std::string writers = CommandWriters(s);
    if (writers != writers_reported && !writers.empty()) {
      runtime::Log(runtime::LogLevel::kWarn, ctx.name,
                   "more than one JointCommand writer matched: " + writers);
    }
    writers_reported = writers;
    component.SetCommandWriters(writers);
  });
  runtime::CycleDriver driver(ctx, component, notifier);
  if (!component.AwaitPeers(30s)) return driver.PeerFailureStatus();
  if (!driver.lockstep() && !component.AwaitRun()) return 0;
  if (!device->Enable(true)) {
    runtime::Log(ctx.name, device->Describe() + ": the amplifiers refused to enable");
    return 1;
  }

  JointIoCycle cycle({config.joint_io, config.nominal}, commands.LivelinessLost());
  const double h = ctx.timing.h_s;
  const auto period_ns = static_cast<std::uint64_t>(h * 1e9);
  const auto liveliness = [&] {
    const tp::ReaderStatus s = commands.Status();
    return CommandLiveliness{s.liveliness_lost, s.alive_writers};
  };
  // A re-arm step's outcome, before the cycle's torque goes out (the device sees a reset first).
  const auto report_rearm = [&](const JointIoRearm& r, double t, std::uint64_t seq) {
    if (r.reset_device) {
      runtime::Log(ctx.name, "cycle " + std::to_string(seq) + ": re-arm after a device fault: " +
                                 "resetting the faults of " + device->Describe());
      if (!device->Enable(true))
        runtime::Log(runtime::LogLevel::kWarn, ctx.name, "the device refused the fault reset");
    }
    if (r.refused)
      component.SetModeAndLog(msg::Mode::kSafeStop, JointIoRearmRefusedReason(t, seq, r.faults));
    if (r.rearmed) component.SetModeAndLog(msg::Mode::kRunning, JointIoRearmReason(t, seq));
  };
  std::optional<DeviceSample> sample;
  std::uint64_t n = 0;  // wall: own cycle count
  // Wall: the cycle count up to which a liveliness loss may be a pause's (ticks skipped then).
  const std::uint64_t lease_periods = ctx.qos.periodic.liveliness_lease
                                          ? ctx.qos.periodic.liveliness_lease->count() / period_ns
                                          : 0;
  std::uint64_t overruns_seen = 0, pause_grace_until = 0;
  const auto run_cycle = [&] {
    const std::uint64_t seq = driver.lockstep() ? sample->seq : n;
    const double t = driver.lockstep() ? sample->t_s : static_cast<double>(seq) * h;
    const JointIoReadout r = cycle.Read(*sample, t);
    if (r.stopped) {  // t: this cycle's (wall: joint_io's own count, repeats included)
      if (r.faults != 0)
        runtime::Log(ctx.name, device->Describe() + " reports: " + DeviceFaultNames(r.faults));
      component.SetModeAndLog(msg::Mode::kSafeStop, JointIoSafeStopReason(t, seq, r.stop_reason));
    }
    component.counters().samples_rejected += r.samples_rejected;
    if (r.report)
      runtime::Log(ctx.name, "device sample " + std::to_string(sample->seq) + ": invalid");
    if (!r.valid) {  // no JointState, no answer; a device fault can still be reset
      if (cycle.device_faulted()) report_rearm(cycle.StepRearm(component.TakeRearm()), t, seq);
      return device->Apply(sample->seq, r.tau_applied_Nm);
    }
    n += driver.lockstep() ? 0 : 1;
    if (component.counters().overruns != overruns_seen) {  // wall: ticks were just skipped
      overruns_seen = component.counters().overruns;
      pause_grace_until = n + 2 * lease_periods;  // the middleware's lease timer runs late too
    }
    const std::uint64_t stamp =
        driver.lockstep() ? wire::SimStampNs(seq, h) : runtime::MonotonicNs();
    state_writer.Write(wire::ToJointState(r, seq, stamp, ctx.name));

    // The answers. Every command that arrives is screened; one that does not answer this
    // sample (stale, repeated, a rogue writer) is refused, and waiting goes on until an
    // accepted answer is in and every writer that answered recently has answered (two
    // different answers: a conflict). Wall: until the deadline at most; lockstep: however
    // long the controller takes, then kLockstepGraceNs for the others.
    const auto screen = [&](const CommandView& c) {
      if (!cycle.Screen(c, seq, stamp, driver.lockstep() ? 0 : runtime::MonotonicNs())) {
        ++component.counters().samples_rejected;
        return 0;
      }
      return cycle.Usable(c) ? 1 : 2;
    };
    if (driver.lockstep()) {
      std::uint64_t answered_at = 0;
      const auto ready = [&] {
        if (ctx.stop->requested() || book.Complete(seq, screen)) return true;
        if (!book.Answered(seq)) return false;
        if (answered_at == 0) answered_at = runtime::MonotonicNs();
        return runtime::MonotonicNs() >= answered_at + kLockstepGraceNs;
      };
      while (!notifier.WaitFor(ready, answered_at ? std::chrono::nanoseconds(kLockstepGraceNs)
                                                  : std::chrono::nanoseconds(kPoll)) &&
             !cycle.StopWaiting(liveliness())) {
        component.MaybePublish();
      }
    } else {
      const std::uint64_t deadline = stamp + period_ns * 8 / 10, now = runtime::MonotonicNs();
      if (now < deadline) {
        notifier.WaitFor([&] { return ctx.stop->requested() || book.Complete(seq, screen); },
                         std::chrono::nanoseconds(deadline - now));
      }
    }
    if (ctx.stop->requested()) return;
    AnswersTo answers;
    {
      std::lock_guard<std::mutex> lock(notifier.mutex());
      answers = book.Judge(seq, [&](const CommandView& c, std::uint64_t s, std::uint64_t st) {
        return cycle.Screen(c, s, st, 0) && cycle.Usable(c);  // late by construction: no age
      });
    }
    component.counters().samples_rejected += answers.late_refused;

    const JointIoAnswer a = cycle.Answer(
        {seq, t, stamp, driver.lockstep() ? 0 : runtime::MonotonicNs(), sample->seq,
         answers.answer ? std::optional<CommandView>(answers.answer->View()) : std::nullopt,
         answers.conflict, answers.late_conflicts, component.TakeRearm(), liveliness(),
         n < pause_grace_until});
    component.counters().conflicting_answers += a.conflicting_answers;
    if (a.conflicting_answers > 0 && a.report_event) {
      runtime::Log(ctx.name, "cycle " + std::to_string(seq) + ": " +
                                 (answers.conflict ? "two answers" : "a late second answer") +
                                 " from " + WriterName(answers.first) + " and " +
                                 WriterName(answers.second) + ": neither applied");
    }
    if (a.latency_us) component.latency().Add(*a.latency_us);
    component.counters().deadline_missed += a.deadline_missed;
    component.counters().samples_rejected += a.samples_rejected;
    component.counters().torque_rate_limited += a.torque_rate_limited;
    if (a.report_event)
      runtime::Log(ctx.name, "cycle " + std::to_string(seq) + ": " + SafetyEventName(a.event));
    report_rearm({a.rearmed, a.reset_device, a.rearm_refused, a.refused_faults}, t, seq);
    if (a.stopped)
      component.SetModeAndLog(msg::Mode::kSafeStop, JointIoSafeStopReason(t, seq, a.stop_reason));
    if (a.report_rate_limit) runtime::Log(ctx.name, JointIoRateLimitReport(seq, a.tau_Nm));
    device->Apply(sample->seq, a.tau_Nm);  // the plant steps once per sample answered
    ++component.counters().cycles;
  };
  if (driver.lockstep()) {
    // The device's silence on wall-clock time: no sample within the periodic stream's lease
    // (the bound the controller's liveliness has) after a torque was applied, while the task
    // has samples to come, is the encoder stream lost (the plant killed or its link gone).
    const auto silence_ns = static_cast<std::uint64_t>(
        ctx.qos.periodic.liveliness_lease.value_or(std::chrono::seconds(10)).count());
    const auto steps = static_cast<std::uint64_t>(std::llround(ctx.timing.duration_s / h));
    std::uint64_t seen = 0;              // device samples consumed
    std::uint64_t waiting_since_ns = 0;  // since the last sample's cycle ended; 0: none yet
    bool silence_reported = false;
    std::optional<DeviceSample> last;
    driver.RunEachStep(
        [&](std::chrono::nanoseconds timeout) {
          if (last && waiting_since_ns == 0) waiting_since_ns = runtime::MonotonicNs();
          sample = device->WaitNext(seen, timeout);
          if (sample) {
            seen = sample->received;
            last = sample;
            waiting_since_ns = 0;
            return true;
          }
          if (last && !silence_reported && !component.finished() && last->seq + 1 < steps &&
              runtime::MonotonicNs() - waiting_since_ns >= silence_ns) {
            silence_reported = true;
            runtime::Log(ctx.name, device->Describe() + ": no new sample for " +
                                       std::to_string(silence_ns / 1'000'000) +
                                       " ms of wall time after sample " +
                                       std::to_string(last->seq));
            if (cycle.DeviceSilent())
              component.SetModeAndLog(
                  msg::Mode::kSafeStop,
                  JointIoSafeStopReason(last->t_s, last->seq, SafetyEvent::kDeviceLost));
          }
          return false;
        },
        run_cycle);
  } else {
    driver.RunPeriodic(
        period_ns, [&] { return (sample = device->Latest()).has_value(); }, run_cycle);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string device_override;
  imp::runtime::ProcessSpec spec{"joint_io", "imp_joint_io", kUsage};
  spec.add_options = [&](CLI::App& app) {
    app.add_option("--device", device_override,
                   "joint device: plant (the simulated plant's) or a plug-in NAME (found beside "
                   "imp_joint_io) or PATH; default joint_io.device");
  };
  return imp::runtime::RunProcess(
      argc, argv, spec,
      [&](const imp::SystemFile& file, const imp::runtime::ProcessOptions&) {
        const std::string plugin_dir = imp::ExecutableDir();
        JointIoSetup setup{imp::LoadJointIoProcessConfig(file, plugin_dir), nullptr};
        setup.config.device = imp::OverrideDevice(setup.config.device, device_override, plugin_dir);
        if (!setup.config.device.plugin.empty()) {  // before any DDS entity: refused, exit 2
          static const std::string kName = "joint_io";
          const ImpJointDeviceHost host{nullptr, LogLine, const_cast<std::string*>(&kName)};
          setup.plugin_device = imp::OpenPluginDevice(setup.config.device, host);
          imp::runtime::Log(kName, "device " + setup.plugin_device->Describe() + " (" +
                                       setup.config.device.plugin_file + "): self-check passed");
        }
        return setup;
      },
      Run);
}
