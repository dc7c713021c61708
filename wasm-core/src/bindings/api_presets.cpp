// C API over the preset geometry: exact mass properties and the per-face field sampling
// (src/presets/, docs/presets.md). Bad input is refused with HH_BAD_ARGUMENT and a message;
// nothing is written on failure.
#include <algorithm>
#include <vector>

#include "bindings/api_errors.h"
#include "bindings/mesh_args.h"
#include "presets/face_model.h"
#include "presets/mass_properties.h"

using namespace hedgehog;

extern "C" {

int hh_mass_properties(const double* vertices, int n_vertices, const int* triangles,
                       int n_tris, int thin, double density, double* mass, double* com,
                       double* inertia) {
  if (!mass || !com || !inertia) return fail(HH_BAD_ARGUMENT, "null output array");
  MassProperties props;
  const std::string error =
      mass_properties(mesh_args(vertices, n_vertices, triangles, n_tris), thin != 0, density,
                      props);
  if (!error.empty()) return fail(HH_BAD_ARGUMENT, error);
  *mass = props.mass;
  for (int i = 0; i < 3; ++i) {
    com[i] = props.com[i];
    for (int j = 0; j < 3; ++j) inertia[3 * i + j] = props.inertia(i, j);
  }
  return HH_OK;
}

int hh_sample_mesh_fields(const double* vertices, int n_vertices, const int* triangles,
                          int n_tris, int closed, int samples, double* force, double* torque,
                          double* rotational_drag) {
  if (!force || !torque || !rotational_drag) return fail(HH_BAD_ARGUMENT, "null output array");
  if (samples < 1 || samples > 100000) return fail(HH_BAD_ARGUMENT, "samples must be in 1..100000");
  // Computed into scratch first so that a failure writes nothing.
  std::vector<double> f(3 * std::size_t(samples)), t(3 * std::size_t(samples)), c(3);
  const std::string error = sample_mesh_fields(mesh_args(vertices, n_vertices, triangles, n_tris),
                                               closed != 0, samples, f.data(), t.data(),
                                               c.data());
  if (!error.empty()) return fail(HH_BAD_ARGUMENT, error);
  std::copy(f.begin(), f.end(), force);
  std::copy(t.begin(), t.end(), torque);
  std::copy(c.begin(), c.end(), rotational_drag);
  return HH_OK;
}

}  // extern "C"
