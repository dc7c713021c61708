// hh_last_error and the helpers every binding uses to report bad input.
#include "bindings/api_errors.h"

#include <cmath>

namespace hedgehog {
namespace {
std::string& last_error() {
  static std::string message;
  return message;
}
}  // namespace

int fail(int status, const std::string& message) {
  last_error() = message;
  return status;
}

bool all_finite(const double* values, long n) {
  for (long i = 0; i < n; ++i)
    if (!std::isfinite(values[i])) return false;
  return true;
}

}  // namespace hedgehog

extern "C" const char* hh_last_error(void) { return hedgehog::last_error().c_str(); }
