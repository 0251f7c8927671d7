#pragma once
// JSON as the project writes it: nlohmann-json values that keep their keys in the order they
// were set (readers see the fields as documented), and one way to turn them into text that is
// valid JSON whatever bytes a string holds (a reason off the wire, a file name).

#include <nlohmann/json.hpp>
#include <string>

namespace imp {

/// A JSON value whose objects keep insertion order.
using Json = nlohmann::ordered_json;

/// `value` as text: one line for `indent` < 0, else pretty-printed with that indent. Quotes,
/// backslashes and control characters are escaped; UTF-8 passes as it is; bytes that are not
/// UTF-8 become U+FFFD instead of an exception.
inline std::string DumpJson(const Json& value, int indent = -1) {
  return value.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace imp
