// C API over the mesh estimates of the terms beyond OmniAD: hh_added_mass (the equivalent
// ellipsoid, presets/added_mass.h) and hh_rotational_lift (the strip integral,
// presets/rotational_lift.h). Bad input is refused with HH_BAD_ARGUMENT and a message;
// nothing is written on failure.
#include "bindings/api_errors.h"
#include "bindings/mesh_args.h"
#include "bindings/param_checks.h"
#include "presets/added_mass.h"
#include "presets/rotational_lift.h"
#include "presets/surface_panels.h"
#include "sim/surface_loads.h"

using namespace hedgehog;

namespace {

void write(const Eigen::Matrix3d& m, double* out) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[3 * i + j] = m(i, j);
}
}  // namespace

extern "C" {

int hh_added_mass(const double* vertices, int n_vertices, const int* triangles, int n_tris,
                  int thin, double density, double* A_out, double* B_out) {
  if (!A_out || !B_out) return fail(HH_BAD_ARGUMENT, "null output array");
  // The fluid's density within the range a design allows for air.density.
  const hh_param_field& air = *sim_field("air.density");
  if (!(density >= air.min && density <= air.max))
    return fail(HH_BAD_ARGUMENT, "density: " + number_text(density) +
                                     " is out of range, must be in [" + number_text(air.min) +
                                     ", " + number_text(air.max) + "] " + air.unit);
  AddedMass added;
  const std::string error =
      mesh_added_mass(mesh_args(vertices, n_vertices, triangles, n_tris), thin != 0, density,
                      added);
  if (!error.empty()) return fail(HH_BAD_ARGUMENT, error);
  write(added.translational, A_out);
  write(added.rotational, B_out);
  return HH_OK;
}

int hh_rotational_lift(const double* vertices, int n_vertices, const int* triangles,
                       int n_tris, double* c_out) {
  if (!c_out) return fail(HH_BAD_ARGUMENT, "null output array");
  Eigen::Vector3d c;
  const std::string error =
      mesh_rotational_lift(mesh_args(vertices, n_vertices, triangles, n_tris), c);
  if (!error.empty()) return fail(HH_BAD_ARGUMENT, error);
  for (int i = 0; i < 3; ++i) c_out[i] = c[i];
  return HH_OK;
}

int hh_body_rotational_lift(const double* vertices, int n_vertices, const int* triangles,
                            int n_tris, int thin, double* c_out, double* arm_out) {
  if (!c_out || !arm_out) return fail(HH_BAD_ARGUMENT, "null output array");
  Eigen::Vector3d c, arm;
  const std::string error = mesh_body_rotational_lift(
      mesh_args(vertices, n_vertices, triangles, n_tris), thin != 0, c, arm);
  if (!error.empty()) return fail(HH_BAD_ARGUMENT, error);
  for (int i = 0; i < 3; ++i) c_out[i] = c[i], arm_out[i] = arm[i];
  return HH_OK;
}

int hh_surface_panels(const double* vertices, int n_vertices, const int* triangles, int n_tris,
                      int closed, double* rows_out, int* count_out) {
  if (!rows_out || !count_out) return fail(HH_BAD_ARGUMENT, "null output array");
  double rows[6 * kMaxSurfacePanels] = {};
  int count = 0;
  const std::string error = mesh_surface_panels(
      mesh_args(vertices, n_vertices, triangles, n_tris), closed != 0, rows, count);
  if (!error.empty()) return fail(HH_BAD_ARGUMENT, error);
  for (int i = 0; i < 6 * count; ++i) rows_out[i] = rows[i];
  *count_out = count;
  return HH_OK;
}

}  // extern "C"
