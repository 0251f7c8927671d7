#pragma once
// Strict parsing of numeric command-line values: the whole text must be a number in range, and
// the error names the option (e.g. "--domain: expected an integer in 0..230, got 'x'").

#include <functional>
#include <string>

namespace imp::runtime {

/// The integer in `text`, within [lo, hi]; throws imp::Error naming `option` otherwise.
long ParseIntOption(const std::string& option, const std::string& text, long lo, long hi);
/// The finite number in `text`, within [lo, hi]; throws imp::Error naming `option` otherwise.
double ParseDoubleOption(const std::string& option, const std::string& text, double lo, double hi);
/// true for "on", false for "off"; throws imp::Error naming `option` otherwise.
bool ParseOnOffOption(const std::string& option, const std::string& text);

/// Walks a command line of `--name value` pairs, calling `on_option(name, value)` for each (it
/// throws imp::Error for a name it does not know). Prints `usage` and returns false on --help
/// or -h; throws imp::Error for a last option without a value.
bool ForEachOption(int argc, char** argv, const char* usage,
                   const std::function<void(const std::string&, const std::string&)>& on_option);

}  // namespace imp::runtime
