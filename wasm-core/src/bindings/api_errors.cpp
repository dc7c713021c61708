// hh_last_error, hh_last_run_note and the helpers every binding uses to report bad input.
#include "bindings/api_errors.h"

#include <cmath>

namespace hedgehog {
namespace {
std::string& last_error() {
  static std::string message;
  return message;
}
std::string& run_note() {
  static std::string note;
  return note;
}
}  // namespace

void set_run_note(const std::string& note) { run_note() = note; }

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
extern "C" const char* hh_last_run_note(void) { return hedgehog::run_note().c_str(); }
