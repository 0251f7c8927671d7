#include "runtime/cli.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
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

bool ParseOnOffOption(const std::string& option, const std::string& text) {
  if (text != "on" && text != "off") {
    throw Error(option + ": expected on or off, got '" + text + "'");
  }
  return text == "on";
}

bool ForEachOption(int argc, char** argv, const char* usage,
                   const std::function<void(const std::string&, const std::string&)>& on_option) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::printf("%s", usage);
      return false;
    }
    if (i + 1 >= argc) throw Error("option '" + a + "' needs a value (or is unknown)");
    on_option(a, argv[++i]);
  }
  return true;
}

}  // namespace imp::runtime
