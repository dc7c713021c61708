// The sets hh_set_create made (api_contact.cpp), by handle, for hh_simulate_on_set.
#pragma once

#include "sim/static_mesh.h"

namespace hedgehog {

// The set of a handle, or nullptr.
const StaticMesh* contact_set(int handle);

}  // namespace hedgehog
