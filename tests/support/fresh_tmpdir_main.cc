// The main of every system test binary: GoogleTest's, with ::testing::TempDir() a fresh folder
// of this process (TEST_TMPDIR), so that tests run side by side (ctest -j, label "parallel")
// never share a log folder, a key set or a recording. The folder is removed when every test
// passed and kept, and named, when one failed.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <string>

int main(int argc, char** argv) {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/imp-test-XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) {
    std::perror(("cannot make a temporary folder " + pattern).c_str());
    return 1;
  }
  setenv("TEST_TMPDIR", pattern.c_str(), 1);
  ::testing::InitGoogleTest(&argc, argv);
  const int status = RUN_ALL_TESTS();
  if (status == 0) {
    std::error_code ignored;  // a child still writing there is no failure of the test
    std::filesystem::remove_all(pattern, ignored);
  } else {
    std::fprintf(stderr, "test files kept in %s\n", pattern.c_str());
  }
  return status;
}
