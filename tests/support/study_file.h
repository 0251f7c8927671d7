#pragma once
// A study file (design/study.h) for tests: written into the test's temporary folder, starting
// from the shipped configuration. Header-only, shared by the tests of imp_design sweep and
// imp_run --study.

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace imp::test {

/// Writes TempDir()/NAME.yaml: `config:` the shipped configuration, then `body`; its path.
inline std::string WriteStudy(const std::string& name, const std::string& body) {
  const std::string path = ::testing::TempDir() + "/" + name + ".yaml";
  std::ofstream(path) << "config: " << IMP_DEFAULT_CONFIG << "\n" << body;
  return path;
}

}  // namespace imp::test
