#pragma once
// A check of an option's value for CLI11 from the project's own parser of that value, worded as
// every binary words it: CLI11 puts the option's name in front ("--law: unknown control law
// 'pid' (expected ...)") and imp::cli::Parse reports it as a usage error (exit status 2).

#include <CLI/CLI.hpp>
#include <exception>
#include <string>
#include <utility>

namespace imp::cli {

/// The text is accepted by `parse`, a function of the text that throws (imp::Error, ...) with
/// the reason when it is not; that reason is the message. `description` is shown in --help
/// (e.g. "NAME").
template <class Parse>
CLI::Validator ParsedBy(Parse parse, std::string description = "") {
  return CLI::Validator(
      [parse = std::move(parse)](std::string& text) -> std::string {
        try {
          parse(text);
          return "";
        } catch (const std::exception& e) {
          return e.what();
        }
      },
      std::move(description));
}

}  // namespace imp::cli
