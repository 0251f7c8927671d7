#include "runtime/cli.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "imp/error.h"

namespace imp::runtime {

long ParseIntOption(const std::string& option, const std::string& text, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end == text.c_str() || *end != '\0' || errno == ERANGE || v < lo || v > hi) {
    std::ostringstream s;
    s << option << ": expected an integer in " << lo << ".." << hi << ", got '" << text << "'";
    throw Error(s.str());
  }
  return v;
}

double ParseDoubleOption(const std::string& option, const std::string& text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0' || !std::isfinite(v) || v < lo ||
      v > hi) {
    std::ostringstream s;
    s << option << ": expected a number in [" << lo << ", " << hi << "], got '" << text << "'";
    throw Error(s.str());
  }
  return v;
}

}  // namespace imp::runtime
