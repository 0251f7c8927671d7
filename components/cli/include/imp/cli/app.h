#pragma once
// The command line of every binary: CLI11 with the project's --version and one way to report a
// usage error ("NAME: usage error: WHAT" and a pointer to --help, exit status 2).

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

namespace imp::cli {

/// Exit status of a binary: 0 done, 1 runtime failure (DDS, device, I/O), 2 usage or configuration.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

/// A CLI11 application named `name` (the binary, e.g. "imp_run") with `description`, -h/--help
/// and --version (project version and git commit).
std::unique_ptr<CLI::App> MakeApp(const std::string& name, const std::string& description);

/// Parses the command line into `app`. Returns -1 when the program should go on, otherwise
/// the exit status: 0 after --help or --version (printed on stdout), 2 after a usage error
/// (printed on stderr as UsageError words it).
int Parse(CLI::App& app, int argc, const char* const* argv);

/// "NAME: usage error: WHAT\nRun 'NAME --help' for the options." on stderr; returns kExitUsage.
int UsageError(const std::string& name, const std::string& what);

/// "NAME VERSION (git COMMIT)".
std::string VersionLine(const std::string& name);

}  // namespace imp::cli
