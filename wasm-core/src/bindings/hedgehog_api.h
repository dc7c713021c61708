// The core's public face: a small C API over plain row-major double arrays, the same for the
// WebAssembly module (exported as _hh_*) and for native tests. Every function that can fail
// returns 0 on success or a non-zero hh_status, and hh_last_error() then says why.
// Shapes: K = (N+1)^2 coefficient rows of 3, M sample rows of 3, n direction rows of 3.
#pragma once

#include "bindings/sim_layout.h"
#include "sim/frame_layout.h"

#ifdef __cplusplus
extern "C" {
#endif

enum hh_status {
  HH_OK = 0,
  HH_BAD_ARGUMENT = 1,  // a size, index, or parameter out of range, or a non-finite value
  HH_NOT_CONVERGED = 2  // a factorisation failed (matrix not positive definite)
};

const char* hh_last_error(void);

// --- spherical harmonics and samples ------------------------------------------------------
int hh_sh_count(int degree);
// out: n x K basis values at the directions (normalised inside).
int hh_sh_eval(int degree, const double* dirs, int n, double* out);
// The textbook definition (trig and factorials); slow, for tests and the naive baseline.
int hh_sh_eval_definition(int degree, const double* dirs, int n, double* out);
// out: n x 3, the field sum_k Y_k(d) coeffs[k] at each direction.
int hh_field_eval(int degree, const double* coeffs, const double* dirs, int n, double* out);
// out: M x 3 Fibonacci directions.
int hh_samples(int count, double* out);

// --- the fit (HedgehogAD eq. 2-3) and the edits of model.md ---------------------------------
// The fit minimises ||Y A' - C_edited||^2 + lambda ||W^1/2 (A' - A)||^2, W = diag(w(l)) the
// prior's degree weight (model.md "A smoother fit"; w(l) in fit/prior.h).
enum hh_fit_prior {
  HH_PRIOR_PAPER = 0,  // w = 1: the paper's fit, the default
  HH_PRIOR_SMOOTH = 1  // w(l) = ((20 + l(l+1)) / 92)^3, a Sobolev-type weight
};
// A fitter holds Y (M x K) and, per (lambda, prior), the Cholesky factor of Y W^-1 Y^T +
// lambda I and (formed on the first hh_edit or by hh_fitter_prepare) G = (Y W^-1 Y^T +
// lambda I)^-1 and P = W^-1 Y^T G. Handles are small positive ints; the factorisation for one
// (M, N, lambda, prior) is built on first use and cached inside the module, so creating a
// second fitter with the same numbers is cheap.
int hh_fitter_create(int samples, int degree, double lambda, int prior);  // > 0, or 0
void hh_fitter_destroy(int fitter);
// Forms G and P now (shared by every fitter of the same numbers), so that the first hh_edit
// does not: a fit from zero (hh_fit_arrows) never needs them.
int hh_fitter_prepare(int fitter);

enum hh_edit_op {
  HH_OP_SCALE = 0,   // params[0] = factor > 0
  HH_OP_ROTATE = 1,  // params[0..3) = unit axis (body frame), params[3] = angle (rad)
  HH_OP_SET = 2,     // params[0..3) = vector
  HH_OP_SMOOTH = 3,  // params[0] = strength in [0, 1]
  HH_OP_RESET = 4    // no params; uses origin_arrows
};

// Apply one edit to the field with coefficients A (K x 3) and arrows C = Y A (M x 3).
// indices: the selection S (distinct, 0..M-1), weights in (0, 1] or NULL for all 1.
// origin_arrows (M x 3) is needed by HH_OP_RESET only (may be NULL otherwise).
// Writes A' (K x 3) and the new arrows Y A' (M x 3); on failure writes nothing.
int hh_edit(int fitter, const double* A, const double* C, const double* origin_arrows,
            int op, const double* params, const int* indices, const double* weights,
            int selected, double* A_out, double* C_out);
// The same edit fitted by the paper's dense form (Y^T Y + lambda W)^-1 (Y^T C_edited +
// lambda W A): the reference for tests and the fit_direct_ms baseline. lambda must be > 0.
int hh_edit_dense(int fitter, const double* A, const double* C, const double* origin_arrows,
                  int op, const double* params, const int* indices, const double* weights,
                  int selected, double* A_out, double* C_out);
// Drops the cached K x K factor of the dense form, so that the next hh_edit_dense factors
// Y^T Y + lambda W again: the benchmark times the paper's per-edit solve this way.
int hh_fitter_drop_dense_factor(int fitter);
// Fit a whole field from target arrows (M x 3) starting from A = 0 (all samples selected):
// how presets get their coefficients. Writes A (K x 3) and Y A (M x 3).
int hh_fit_arrows(int fitter, const double* target_arrows, double* A_out, double* C_out);
// C = Y A for the fitter's samples.
int hh_arrows(int fitter, const double* A, double* C_out);

// --- simulation (OmniAD loads, added mass, rotational lift and drag, gusts, RK4, ground) ----
// params: HH_SIM_PARAMS doubles laid out as sim_layout.h says (generated from
// web/design/sim-layout.ts: offsets HH_P_*, and per field its key path, range and default).
// One frame is HH_FRAME_VALUES doubles, in the CSV order of formats.md, laid out as
// sim/frame_layout.h says (generated from web/design/trajectory.ts FRAME_FIELDS: HH_FRAME_*).
// HH_END_REST: a settling run (sim.contact "settle") came to rest (docs/physics.md).
enum hh_sim_end { HH_END_DURATION = 0, HH_END_GROUND = 1, HH_END_DIVERGED = 2, HH_END_REST = 3 };
enum hh_sim_mode { HH_SIM_FAST = 0, HH_SIM_EXACT = 1 };
// Frames a run of this duration and fps can produce (the buffer size for hh_simulate).
int hh_sim_max_frames(double duration, double fps);
// vertices: n_vertices x 3 body-frame mesh vertices for ground contact (NULL/0: the centre
// of mass). Writes up to max_frames frames; *frame_count and *end say what happened.
int hh_simulate(const double* params, int degree, const double* force_coeffs,
                const double* torque_coeffs, const double* vertices, int n_vertices, int mode,
                double* frames, int max_frames, int* frame_count, int* end);
// hh_simulate whose settling run (sim.contact "settle") also lands on the set `set` (a handle
// of hh_set_create; 0: none, exactly hh_simulate). A "stop" run ignores the set.
int hh_simulate_on_set(const double* params, int degree, const double* force_coeffs,
                       const double* torque_coeffs, const double* vertices, int n_vertices,
                       int mode, int set, double* frames, int max_frames, int* frame_count,
                       int* end);
// After hh_simulate: "" when the run ended at its duration or the ground, else why it
// diverged, e.g. "diverged at t = 1.25 s: speed 1.002e+03 m/s above 1e3 m/s".
const char* hh_last_run_note(void);

// --- contact and settling (sim/contact.h; docs/physics.md "Contact and settling") ---------
// The set: a static triangle mesh in world coordinates (n_tris x 3 vertex indices), copied and
// given its bounding-volume hierarchy. Returns a handle > 0, or 0 with hh_last_error (no
// triangles, a bad index, a non-finite coordinate, more than 2e6 triangles).
int hh_set_create(const double* vertices, int n_vertices, const int* triangles, int n_tris);
void hh_set_destroy(int set);
// The contact hull of body-frame vertices (sim/contact_hull.h): at most max_points (1..48)
// points, 3 doubles each, written to out; returns their count (0 on bad input; NULL/0
// vertices: the centre of mass, one point).
int hh_contact_hull(const double* vertices, int n_vertices, int max_points, double* out);

// --- presets from geometry -------------------------------------------------------------------
// Mass properties of a triangle mesh (n_tris x 3 vertex indices). thin != 0: a shell of
// areal density (kg/m^2); else a closed solid of volume density (kg/m^3). Writes mass, the
// centre of mass (3) and the inertia tensor about it (9, row-major).
int hh_mass_properties(const double* vertices, int n_vertices, const int* triangles,
                       int n_tris, int thin, double density, double* mass, double* com,
                       double* inertia);
// The per-face quasi-steady model of model.md sampled at `samples` Fibonacci directions:
// force (M x 3, m^2), torque about the origin (M x 3, m^3) and c_rot (3, m^5). The mesh must
// already be centred on its centre of mass. closed != 0: windward faces only.
int hh_sample_mesh_fields(const double* vertices, int n_vertices, const int* triangles,
                          int n_tris, int closed, int samples, double* force, double* torque,
                          double* rotational_drag);
// The added-mass tensors of the mesh's equivalent ellipsoid (model.md; presets/added_mass.h):
// A (9, kg) and B (9, kg m^2), row-major, body frame, for air (or water) of this density
// (kg/m^3). thin != 0: principal axes of the area's second moments, else of the volume's.
// The mesh must already be centred on its centre of mass.
int hh_added_mass(const double* vertices, int n_vertices, const int* triangles, int n_tris,
                  int thin, double density, double* A_out, double* B_out);
// The thin-shape rotational-lift coefficients c_R (3, m^3) of the mesh (model.md;
// presets/rotational_lift.h: C_R = pi times the strip integral of the squared chord in the
// plane of the two largest principal extents). Centred on its centre of mass as above.
int hh_rotational_lift(const double* vertices, int n_vertices, const int* triangles,
                       int n_tris, double* c_out);
// The design's default c_R (3, m^3): the strip integrals above with the finite-span factor
// of the planform's aspect ratio and the thickness factor, and the lift's aerodynamic centre
// per body axis (3, m: a quarter of the mean chord) (presets/rotational_lift.h).
// thin != 0: a thin shell (principal axes of area), else a solid (of volume).
int hh_body_rotational_lift(const double* vertices, int n_vertices, const int* triangles,
                            int n_tris, int thin, double* c_out, double* arm_out);
// The surface panels of the rotation coupling (presets/surface_panels.h, sim/surface_loads.h):
// at most 16 rows [x, y, z, a n_x, a n_y, a n_z] into rows_out (room for 96 doubles), their
// number into count_out. closed != 0: a solid's outward panels (felt on the windward side).
int hh_surface_panels(const double* vertices, int n_vertices, const int* triangles, int n_tris,
                      int closed, double* rows_out, int* count_out);

#ifdef __cplusplus
}
#endif
