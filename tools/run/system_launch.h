#pragma once
// The command lines imp_run starts: each process of the system with the run's options (through
// the --launch plan's wrapper when there is one), and imp_record for --record.

#include <string>
#include <vector>

#include "imp/impedance_law.h"
#include "run/run_options.h"
#include "run/supervisor.h"

namespace imp::tools {

/// The five processes for `law`, in start order; binaries in `bin_dir`, logs
/// LOGS/<law>_<name>.log.
std::vector<ChildSpec> SystemProcesses(const RunOptions& o, const Law& law,
                                       const std::string& bin_dir);

/// The order to stop them and the device boxes in, as idl/contract.yaml's stop_order gives it
/// (contract::kStopOrder): the loop's clock first, so that no cycle runs on the inputs of a
/// process already gone (the controller would rightly hold the arm on a stale Wrench), and the
/// hardware last.
std::vector<std::string> StopOrder();

/// The options of imp_record (`tool` "recorder") or imp_live ("live") shared with the system
/// (config, qos, clock, domain, network, --bridged N with a discovery server and processes of
/// another vendor) and the tool's own vendor (--vendors recorder=..., live=..., else --vendor).
std::vector<std::string> RecorderOptions(const RunOptions& o, const std::string& tool);

/// Whether process `name` reaches the others only through imp_bridge (a discovery server and
/// a vendor other than --vendor).
bool Bridged(const RunOptions& o, const std::string& name);
/// The components that are Bridged, in SystemComponents' order (none without the server).
std::vector<std::string> BridgedComponents(const RunOptions& o);

/// Where the files of `law`'s run go: "LOGS/<law>_" (then "<name>.log", "<name>.misses", ...).
std::string LogPrefix(const RunOptions& o, const Law& law);

/// The recording of `law`: --record FILE, or FILE_<law>.ext with --law all.
std::string RecordingFile(const RunOptions& o, const Law& law);

}  // namespace imp::tools
