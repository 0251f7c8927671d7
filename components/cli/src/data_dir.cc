#include "imp/cli/data_dir.h"

#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

namespace imp::cli {

std::string ProgramDirectory() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0)
    throw std::runtime_error("cannot locate the program's own directory (/proc/self/exe)");
  const std::string self(buf, static_cast<size_t>(n));
  const auto slash = self.find_last_of('/');
  return slash == std::string::npos ? "." : self.substr(0, slash);
}

std::string DataDirectory() {
  const char* override_dir = std::getenv("IMP_DATA_DIR");
  if (override_dir != nullptr && *override_dir != '\0') return override_dir;
  const std::string bin = ProgramDirectory();  // PREFIX/bin: the data is PREFIX/share/...
  const auto slash = bin.find_last_of('/');
  return (slash == std::string::npos || slash == 0 ? std::string() : bin.substr(0, slash)) +
         "/share/impedance_dds";
}

std::string DataPath(const std::string& relative) { return DataDirectory() + "/" + relative; }

std::string DefaultConfigPath() { return DataPath("deploy/config/paper_experiment.yaml"); }

std::string DefaultProfilesDirectory() { return DataPath("sim/profiles"); }

}  // namespace imp::cli
