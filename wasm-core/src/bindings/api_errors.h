// The API's error channel: one message per module instance, set by the failing call.
#pragma once

#include <string>

#include "bindings/hedgehog_api.h"

namespace hedgehog {

// Records the message for hh_last_error() and returns the status, so a call can
// `return fail(HH_BAD_ARGUMENT, "...")`.
int fail(int status, const std::string& message);

// True when all n values are finite.
bool all_finite(const double* values, long n);

}  // namespace hedgehog
