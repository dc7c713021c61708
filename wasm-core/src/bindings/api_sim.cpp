// C API over the simulation: hh_sim_max_frames, hh_simulate (and hh_simulate_on_set) and
// hh_last_run_note (layout in
// sim_layout.h). Everything is validated (param_checks.h) before anything is written. HH_SIM_FAST evaluates the fields from
// a lazily filled direction table (sim/field_table.h) that is kept between calls while the
// fields stay the same, so that an ensemble of falls or a replay reuses its nodes.
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "bindings/api_errors.h"
#include "bindings/param_checks.h"
#include "bindings/contact_sets.h"
#include "sim/field_table.h"
#include "sim/simulation.h"

using namespace hedgehog;

static_assert(int(RunEnd::kDuration) == HH_END_DURATION && int(RunEnd::kGround) == HH_END_GROUND &&
                  int(RunEnd::kDiverged) == HH_END_DIVERGED && int(RunEnd::kRest) == HH_END_REST,
              "run ends match the API");

namespace {
constexpr int kMaxDegree = 60;
constexpr double kMaxSteps = 1e8;  // per run: frames x steps per frame
// Up to this degree the exact sum (K = 36 terms) costs no more than the table's interpolation
// (about 80 ns in WebAssembly): FAST uses it.
constexpr int kExactUpToDegree = 5;

Vec3 vec3_at(const double* p, int at) { return Vec3(p[at], p[at + 1], p[at + 2]); }
Mat3 mat3_at(const double* p, int at) {
  const Mat3 m = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(p + at);
  return 0.5 * (m + m.transpose());  // symmetric to 1e-9 relative once validated
}

// sim.duration and sim.fps, the two fields hh_sim_max_frames needs, checked by their rules.
int check_timing(const double* p) {
  for (const char* key : {"sim.duration", "sim.fps"})
    if (int s = check_sim_field(*sim_field(key), p)) return s;
  return HH_OK;
}

// Validates params (every field by its rule in HH_SIM_FIELDS, then the step count) and
// fills the body, the initial state and the run settings.
int read_params(const double* p, BodyParams& body, State& y, RunSettings& run) {
  if (int s = check_sim_fields(p)) return s;
  const double steps = double(frame_intervals(p[HH_P_DURATION], p[HH_P_FPS])) *
                       double(steps_per_frame(p[HH_P_FPS], p[HH_P_DT]));
  if (steps > kMaxSteps)
    return fail(HH_BAD_ARGUMENT, "sim.dt: more than 1e8 steps in sim.duration (" +
                                     number_text(steps) + " steps of sim.dt at sim.fps)");

  body.mass = p[HH_P_MASS];
  body.inertia = mat3_at(p, HH_P_INERTIA);
  body.density = p[HH_P_DENSITY];
  body.wind = vec3_at(p, HH_P_WIND);
  body.rotational_drag = vec3_at(p, HH_P_ROTATIONAL_DRAG);
  body.gravity = vec3_at(p, HH_P_GRAVITY);
  body.added_mass = mat3_at(p, HH_P_ADDED_MASS);
  body.added_inertia = mat3_at(p, HH_P_ADDED_INERTIA);
  body.rotational_lift = vec3_at(p, HH_P_ROTATIONAL_LIFT);
  body.rotational_lift_arm = vec3_at(p, HH_P_ROTATIONAL_LIFT_ARM);
  GustParams gust;
  gust.seed = std::uint64_t(p[HH_P_GUST_SEED]);
  gust.sigma_h = p[HH_P_GUST_INTENSITY];
  gust.sigma_v = p[HH_P_GUST_INTENSITY + 1];
  gust.f_lo = p[HH_P_GUST_BAND];
  gust.f_hi = p[HH_P_GUST_BAND + 1];
  gust.start = p[HH_P_START];
  body.gust = GustField(body.wind, gust);
  body.surface.set(p + HH_P_SURFACE_PANELS, kMaxSurfacePanels, p[HH_P_SURFACE_ONE_SIDED] != 0);
  prepare_body(body);

  y.x = vec3_at(p, HH_P_POSITION);
  y.q = Quat(p[HH_P_ORIENTATION], p[HH_P_ORIENTATION + 1], p[HH_P_ORIENTATION + 2],
             p[HH_P_ORIENTATION + 3]);
  y.q /= y.q.norm();
  y.v = vec3_at(p, HH_P_VELOCITY);
  y.w = vec3_at(p, HH_P_ANGULAR_VELOCITY);

  run.duration = p[HH_P_DURATION];
  run.dt = p[HH_P_DT];
  run.fps = p[HH_P_FPS];
  run.ground = p[HH_P_GROUND];
  run.settle = p[HH_P_CONTACT] == HH_CONTACT_SETTLE;
  run.material.friction = p[HH_P_FRICTION];
  run.material.restitution = p[HH_P_RESTITUTION];
  return HH_OK;
}

// The FAST mode's table for these fields: the previous one when the fields are the same.
FieldTable& table_for(int degree, const double* force, const double* torque) {
  static std::unique_ptr<FieldTable> table;
  if (!table || !table->holds(degree, force, torque))
    table = std::make_unique<FieldTable>(degree, force, torque, default_table_rows(degree));
  return *table;
}
}  // namespace

extern "C" {

int hh_sim_max_frames(double duration, double fps) {
  double p[HH_SIM_PARAMS] = {};
  p[HH_P_DURATION] = duration;
  p[HH_P_FPS] = fps;
  if (check_timing(p)) return 0;
  return int(frame_intervals(duration, fps) + 1);
}

int hh_simulate(const double* params, int degree, const double* force_coeffs,
                const double* torque_coeffs, const double* vertices, int n_vertices, int mode,
                double* frames, int max_frames, int* frame_count, int* end) {
  return hh_simulate_on_set(params, degree, force_coeffs, torque_coeffs, vertices, n_vertices,
                            mode, 0, frames, max_frames, frame_count, end);
}

int hh_simulate_on_set(const double* params, int degree, const double* force_coeffs,
                       const double* torque_coeffs, const double* vertices, int n_vertices,
                       int mode, int set, double* frames, int max_frames, int* frame_count,
                       int* end) {
  if (!params) return fail(HH_BAD_ARGUMENT, "params: missing");
  BodyParams body;
  State initial;
  RunSettings run;
  if (int s = read_params(params, body, initial, run)) return s;
  if (degree < 0 || degree > kMaxDegree)
    return fail(HH_BAD_ARGUMENT, "degree: must be in 0.." + std::to_string(kMaxDegree));
  const long k = sh_count(degree);
  if (!force_coeffs || !torque_coeffs)
    return fail(HH_BAD_ARGUMENT, "force/torque.coefficients: missing");
  if (!all_finite(force_coeffs, 3 * k))
    return fail(HH_BAD_ARGUMENT, "force.coefficients: not finite");
  if (!all_finite(torque_coeffs, 3 * k))
    return fail(HH_BAD_ARGUMENT, "torque.coefficients: not finite");
  if (n_vertices < 0 || (n_vertices > 0 && !vertices))
    return fail(HH_BAD_ARGUMENT, "vertices: bad array");
  if (!all_finite(vertices, 3L * n_vertices))
    return fail(HH_BAD_ARGUMENT, "vertices: not finite");
  if (mode != HH_SIM_FAST && mode != HH_SIM_EXACT)
    return fail(HH_BAD_ARGUMENT, "mode: must be HH_SIM_FAST or HH_SIM_EXACT");
  if (!frames || !frame_count || !end) return fail(HH_BAD_ARGUMENT, "output: missing");
  if (max_frames < hh_sim_max_frames(run.duration, run.fps))
    return fail(HH_BAD_ARGUMENT, "frames: buffer smaller than hh_sim_max_frames");
  run.vertices = vertices;
  run.vertex_count = n_vertices;
  if (set != 0) {
    run.set = contact_set(set);
    if (!run.set) return fail(HH_BAD_ARGUMENT, "set: no set with handle " + std::to_string(set));
  }

  RunResult result;
  if (mode == HH_SIM_FAST && degree > kExactUpToDegree) {
    result = simulate(body, initial, run, table_for(degree, force_coeffs, torque_coeffs), frames);
  } else {
    ExactFields exact(degree, force_coeffs, torque_coeffs);
    result = simulate(body, initial, run, exact, frames);
  }
  *frame_count = result.frames;
  *end = int(result.end);
  set_run_note(divergence_note(result));
  return HH_OK;
}

}  // extern "C"
