#include "run/recording_check.h"

#include <cstdio>
#include <map>

#include "imp/contract/topic_table.h"
#include "imp/contract/topics.h"
#include "record/recording_gaps.h"

namespace imp::tools {

RecordingBeforeFault CheckRecordingBeforeFault(const std::string& file, std::uint64_t fault_log_ns,
                                               double fault_t_s,
                                               const std::vector<msg::ControllerState>& states) {
  RecordingBeforeFault r;
  std::uint64_t missing = 0;
  for (const record::StreamGaps& g : record::RecordingGapsBefore(file, fault_log_ns)) {
    ++r.streams;
    missing += g.missing;
    if (g.missing > 0) {
      std::fprintf(stderr,
                   "imp_run: recording gap before the fault: %s from %s: %llu of seq %llu..%llu "
                   "missing\n",
                   g.topic.c_str(), g.source.c_str(), static_cast<unsigned long long>(g.missing),
                   static_cast<unsigned long long>(g.first_seq),
                   static_cast<unsigned long long>(g.last_seq));
    }
  }
  std::vector<std::uint64_t> state_seqs;
  for (const msg::ControllerState& st : states) {
    if (st.t_s < fault_t_s && st.header.source == "impedance_controller")
      state_seqs.push_back(st.header.seq);
  }
  const std::uint64_t states_missing = record::MissingFromRecording(
      file, contract::kControllerState, "impedance_controller", state_seqs);
  if (states_missing > 0) {
    std::fprintf(stderr,
                 "imp_run: recording gap before the fault: %llu of the %zu ControllerStates "
                 "received before it are not in the recording\n",
                 static_cast<unsigned long long>(states_missing), state_seqs.size());
  }
  r.states = state_seqs.size();
  r.gaps = missing + states_missing;
  return r;
}

std::string StepStreamsShort(const std::string& file, std::uint64_t steps) {
  const std::map<std::string, std::uint64_t> count = record::MessagesPerTopic(file);
  std::string out;
  for (const contract::TopicInfo& t : contract::AllTopics()) {
    if (t.qos_class != contract::QosClass::kPeriodic &&
        t.qos_class != contract::QosClass::kPeriodicAhead &&
        t.qos_class != contract::QosClass::kState)
      continue;
    const auto n = count.find(t.name);
    const std::uint64_t messages = n == count.end() ? 0 : n->second;
    if (messages < steps) {
      out += std::string(t.name) + ": " + std::to_string(messages) + " of " +
             std::to_string(steps) + " steps; ";
    }
  }
  return out;
}

}  // namespace imp::tools
