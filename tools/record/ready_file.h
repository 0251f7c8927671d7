#pragma once
// The --ready-file of imp_record and imp_live: a file that appears, complete, once the tool is
// ready (imp_run and the tests wait for it).

#include <string>

namespace imp::record {

/// Creates `path` atomically (write + rename) with one line of text; throws imp::Error.
void WriteReadyFile(const std::string& path, const std::string& text);

}  // namespace imp::record
