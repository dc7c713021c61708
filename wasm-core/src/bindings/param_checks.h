// Generic validation of the packed simulation input from the layout table HH_SIM_FIELDS
// (sim_layout.h, generated from web/design/sim-layout.ts), so that the core refuses exactly
// what the TypeScript validator refuses. Per field, after "every value finite":
//   scalar, vector: each component in [min, max] (or (min, max] where min is exclusive);
//   norm: |v| <= max;  quaternion: ||q| - 1| <= 1e-6;
//   spd: symmetric to 1e-9 of its largest entry, principal values in [min, max];
//   psd: symmetric to 1e-9 of its largest entry, principal values >= -1e-12 (largest entry)
//        and <= max;
//   integer: an integer in [min, max];  band: 0 < lo < hi <= max.
// A refusal names the key path and what is allowed, e.g.
//   "body.mass: 1e-300 is out of range, must be in [1e-07, 1000] kg".
#pragma once

#include <string>

#include "bindings/sim_layout.h"

namespace hedgehog {

// HH_OK, or fail(HH_BAD_ARGUMENT, message) for the first field of p that breaks its rule.
int check_sim_field(const hh_param_field& field, const double* p);
int check_sim_fields(const double* p);

// The field of a key path (nullptr if none).
const hh_param_field* sim_field(const char* key);

// x in the fewest significant digits that read back as x ("1e-07", "4294967295").
std::string number_text(double x);

}  // namespace hedgehog
