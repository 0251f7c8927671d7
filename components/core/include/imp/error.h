#pragma once
// The project's one exception type: configuration, design and precondition failures.

#include <stdexcept>
#include <string>

namespace imp {

/// Thrown at module boundaries only (configuration, construction); the control cycle never throws.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// Throws imp::Error with `message` unless `condition` holds (Drake's DRAKE_THROW_UNLESS habit).
inline void ThrowUnless(bool condition, const std::string& message) {
  if (!condition) throw Error(message);
}

}  // namespace imp
