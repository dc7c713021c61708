// The API's error channel: one message per module instance, set by the failing call; and
// the note on the last run (why it diverged), set by every hh_simulate that runs.
#pragma once

#include <string>

#include "bindings/hedgehog_api.h"

namespace hedgehog {

// Records the message for hh_last_error() and returns the status, so a call can
// `return fail(HH_BAD_ARGUMENT, "...")`.
int fail(int status, const std::string& message);

// Records what hh_last_run_note() reports about the last hh_simulate ("" when it ended
// normally, else why it diverged).
void set_run_note(const std::string& note);

// True when all n values are finite.
bool all_finite(const double* values, long n);

}  // namespace hedgehog
