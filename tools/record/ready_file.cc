#include "record/ready_file.h"

#include <cstdio>

#include "imp/error.h"

namespace imp::record {

void WriteReadyFile(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (f == nullptr) throw Error(path + ": cannot write the ready file");
  std::fprintf(f, "%s\n", text.c_str());
  std::fclose(f);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw Error(path + ": cannot rename");
}

}  // namespace imp::record
