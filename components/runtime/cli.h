#pragma once
// Strict command-line values: the whole text must be a number in range, and the error names the
// option (e.g. "--domain: expected an integer in 0..230, got 'x'"). As parse functions and as
// CLI11 validators with the same wording (CLI11 puts the option's name in front).

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace imp::runtime {

/// The integer in `text`, within [lo, hi]; throws imp::Error naming `option` otherwise.
long ParseIntOption(const std::string& option, const std::string& text, long lo, long hi);
/// The finite number in `text`, within [lo, hi]; throws imp::Error naming `option` otherwise.
double ParseDoubleOption(const std::string& option, const std::string& text, double lo, double hi);
/// true for "on", false for "off"; throws imp::Error naming `option` otherwise.
bool ParseOnOffOption(const std::string& option, const std::string& text);

/// Refuses `text` unless it is a dotted IPv4 address; throws imp::Error naming `option`.
void CheckIpv4Option(const std::string& option, const std::string& text);

/// A CLI11 validator: an integer in [lo, hi].
CLI::Validator IntIn(long lo, long hi);
/// A CLI11 validator: a finite number in [lo, hi].
CLI::Validator NumberIn(double lo, double hi);
/// A CLI11 validator: on or off.
CLI::Validator OnOff();
/// A repeatable option ("--allow A --allow B"): `each` gets every value, in order, during
/// parsing (an imp::Error it throws is a usage error).
CLI::Option* AddRepeatable(CLI::App& app, const std::string& name,
                           std::function<void(const std::string&)> each, const std::string& help);

}  // namespace imp::runtime
