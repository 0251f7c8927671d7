#include "imp/cli/app.h"

#include <iostream>

#include "imp/cli/version.h"

namespace imp::cli {

std::unique_ptr<CLI::App> MakeApp(const std::string& name, const std::string& description) {
  auto app = std::make_unique<CLI::App>(description, name);
  app->set_version_flag("--version", VersionLine(name));
  return app;
}

int Parse(CLI::App& app, int argc, const char* const* argv) {
  try {
    app.parse(argc, argv);
    return -1;
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return kExitOk;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << "\n";
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    return UsageError(app.get_name(), e.what());
  }
}

int UsageError(const std::string& name, const std::string& what) {
  std::cerr << name << ": usage error: " << what << "\nRun '" << name << " --help' for the options."
            << std::endl;
  return kExitUsage;
}

std::string VersionLine(const std::string& name) {
  return name + " " + ProjectVersion() + " (git " + GitCommit() + ")";
}

}  // namespace imp::cli
