#include "runtime/cli.h"

#include <arpa/inet.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "imp/error.h"

namespace imp::runtime {
namespace {

// The reason `text` is not an integer in [lo, hi], or "".
std::string IntProblem(const std::string& text, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (!text.empty() && end != text.c_str() && *end == '\0' && errno != ERANGE && v >= lo &&
      v <= hi) {
    return "";
  }
  std::ostringstream s;
  s << "expected an integer in " << lo << ".." << hi << ", got '" << text << "'";
  return s.str();
}

// The reason `text` is not a finite number in [lo, hi], or "".
std::string NumberProblem(const std::string& text, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (!text.empty() && end != text.c_str() && *end == '\0' && std::isfinite(v) && v >= lo &&
      v <= hi) {
    return "";
  }
  std::ostringstream s;
  s << "expected a number in [" << lo << ", " << hi << "], got '" << text << "'";
  return s.str();
}

std::string OnOffProblem(const std::string& text) {
  return text == "on" || text == "off" ? "" : "expected on or off, got '" + text + "'";
}

}  // namespace

long ParseIntOption(const std::string& option, const std::string& text, long lo, long hi) {
  const std::string problem = IntProblem(text, lo, hi);
  if (!problem.empty()) throw Error(option + ": " + problem);
  return std::strtol(text.c_str(), nullptr, 10);
}

double ParseDoubleOption(const std::string& option, const std::string& text, double lo, double hi) {
  const std::string problem = NumberProblem(text, lo, hi);
  if (!problem.empty()) throw Error(option + ": " + problem);
  return std::strtod(text.c_str(), nullptr);
}

void CheckIpv4Option(const std::string& option, const std::string& text) {
  in_addr address{};
  if (inet_pton(AF_INET, text.c_str(), &address) != 1)
    throw Error(option + ": '" + text + "' is not an IPv4 address (expected e.g. 10.0.0.2)");
}

bool ParseOnOffOption(const std::string& option, const std::string& text) {
  const std::string problem = OnOffProblem(text);
  if (!problem.empty()) throw Error(option + ": " + problem);
  return text == "on";
}

CLI::Validator IntIn(long lo, long hi) {
  return CLI::Validator([lo, hi](std::string& text) { return IntProblem(text, lo, hi); },
                        std::to_string(lo) + ".." + std::to_string(hi));
}

CLI::Validator NumberIn(double lo, double hi) {
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  return CLI::Validator([lo, hi](std::string& text) { return NumberProblem(text, lo, hi); },
                        range.str());
}

CLI::Validator OnOff() { return CLI::Validator(OnOffProblem, "on|off"); }

CLI::Option* AddRepeatable(CLI::App& app, const std::string& name,
                           std::function<void(const std::string&)> each, const std::string& help) {
  return app
      .add_option_function<std::vector<std::string>>(
          name,
          [each = std::move(each)](const std::vector<std::string>& values) {
            for (const std::string& v : values) each(v);
          },
          help)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->allow_extra_args(false);
}

}  // namespace imp::runtime
