#pragma once
// Strict parsing of numeric command-line values: the whole text must be a number in range, and
// the error names the option (e.g. "--domain: expected an integer in 0..230, got 'x'").

#include <string>

namespace imp::runtime {

/// The integer in `text`, within [lo, hi]; throws imp::Error naming `option` otherwise.
long ParseIntOption(const std::string& option, const std::string& text, long lo, long hi);
/// The finite number in `text`, within [lo, hi]; throws imp::Error naming `option` otherwise.
double ParseDoubleOption(const std::string& option, const std::string& text, double lo, double hi);

}  // namespace imp::runtime
