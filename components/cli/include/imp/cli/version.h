#pragma once
// The project's version and the git commit it was built from (filled in at build time).

namespace imp {

/// The project version of CMakeLists.txt, e.g. "0.1.0".
const char* ProjectVersion();
/// The commit the binary was built from (`git describe --always --dirty`), or "unknown"
/// outside a git checkout.
const char* GitCommit();

}  // namespace imp
