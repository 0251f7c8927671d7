// libFuzzer harness: ModeCommand as every component classifies it, and Diagnostics as imp_run
// takes them (the reason's safe-stop time, the JSON it is copied into), with arbitrary strings
// and byte values. Input: text, one field per line — target, command, own name; component,
// mode, reason, three latencies (make_seeds.py writes the commands and reports of a real run).
//
// Invariants: only a command addressed to the component (or "*") with a known command value
// runs or stops it; accepted Diagnostics carry a known mode and a [a-z_] name, and their reason,
// whatever its bytes, goes into a JSON line that parses back (unchanged if it was UTF-8); the
// safe-stop time is parsed without exceptions and is finite.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "fuzz_support.h"
#include "imp/contract/topics.h"
#include "imp/json/json.h"
#include "wire/inbound.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace imp;
  std::istringstream text(std::string(reinterpret_cast<const char*>(data), size));
  std::string f[9];
  for (std::string& field : f) std::getline(text, field);
  msg::ModeCommand m;
  m.target = f[0];
  // Any 32-bit value: what a Fast DDS reader delivers.
  m.command = static_cast<msg::Command>(std::strtoul(f[1].c_str(), nullptr, 10));
  const std::string& self = f[2];
  const wire::ModeRequest r = wire::ClassifyModeCommand(m, self);
  const bool mine = m.target == self || m.target == "*";
  fuzz::Check(r != wire::ModeRequest::kRun || (mine && m.command == msg::Command::kRun),
              "ran on a foreign command");
  fuzz::Check(r != wire::ModeRequest::kStop || (mine && m.command == msg::Command::kStop),
              "stopped on a foreign one");
  fuzz::Check(!mine || (m.command != msg::Command::kRun && m.command != msg::Command::kStop) ||
                  r != wire::ModeRequest::kNone,
              "ignored a command addressed to it");

  msg::Diagnostics d;
  d.component = f[3];
  d.mode = static_cast<msg::Mode>(std::strtoul(f[4].c_str(), nullptr, 10));
  d.reason = f[5];
  d.latency_p50_us = std::strtod(f[6].c_str(), nullptr);
  d.latency_p99_us = std::strtod(f[7].c_str(), nullptr);
  d.latency_max_us = std::strtod(f[8].c_str(), nullptr);
  if (wire::ValidDiagnostics(d)) {
    fuzz::Check(msg::IsValid(d.mode), "unknown mode accepted");
    for (char ch : d.component) fuzz::Check((ch >= 'a' && ch <= 'z') || ch == '_', "bad name");
    const Json line = {{"component", d.component}, {"reason", d.reason}};
    const Json back = Json::parse(DumpJson(line));  // throws (a crash) on invalid JSON
    fuzz::Check(back["component"] == d.component, "name changed in JSON");
    bool utf8 = true;  // the strict writer refuses anything else
    try {
      (void)Json(d.reason).dump();
    } catch (const Json::type_error&) {
      utf8 = false;
    }
    fuzz::Check(!utf8 || back["reason"] == d.reason, "UTF-8 reason changed in JSON");
    fuzz::Check(std::isfinite(d.latency_max_us), "non-finite latency accepted");
  }
  if (const auto t = wire::SafeStopTime(d.reason))
    fuzz::Check(std::isfinite(*t), "time not finite");
  return 0;
}
