// The awkward values of the sample factories (test_support.h).

#include "test_support.h"

#include <cmath>
#include <limits>

namespace imp::transport::testing {

std::string FilledString(std::size_t length, int seed) {
  std::string out(length, 'a');
  for (std::size_t k = 0; k < length; ++k) out[k] = static_cast<char>('!' + (seed + k * 7) % 94);
  return out;
}

double AwkwardDouble(int i, int field) {
  switch ((i + field) % 5) {
    case 0:
      return -0.0;
    case 1:
      return std::numeric_limits<double>::denorm_min() * (i + 1);
    case 2:
      return -1.0e300 / (field + 1);
    default:
      return std::nextafter(0.1 * i + field, 1.0e9);
  }
}

}  // namespace imp::transport::testing
