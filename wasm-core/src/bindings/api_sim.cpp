// C API over the simulation: hh_sim_max_frames and hh_simulate (layout in hedgehog_api.h).
// Everything is validated before anything is written. HH_SIM_FAST evaluates the fields from
// a lazily filled direction table (sim/field_table.h) that is kept between calls while the
// fields stay the same, so that an ensemble of falls or a replay reuses its nodes.
#include <cmath>
#include <memory>
#include <string>

#include <Eigen/Eigenvalues>

#include "bindings/api_errors.h"
#include "sim/field_table.h"
#include "sim/simulation.h"

using namespace hedgehog;

static_assert(int(RunEnd::kDuration) == HH_END_DURATION && int(RunEnd::kGround) == HH_END_GROUND &&
                  int(RunEnd::kDiverged) == HH_END_DIVERGED,
              "run ends match the API");
static_assert(kFrameValues == HH_FRAME_VALUES, "frame layout matches the API");

namespace {
constexpr int kMaxDegree = 60;
constexpr double kMaxDuration = 3600;  // s
constexpr double kMaxFps = 10000;
constexpr double kMinDt = 1e-7;       // s
constexpr double kMaxSteps = 1e8;     // per run
// Up to this degree the exact sum (K = 36 terms) costs no more than the table's interpolation
// (about 80 ns in WebAssembly): FAST uses it.
constexpr int kExactUpToDegree = 5;
constexpr double kSymmetryTol = 1e-9;       // relative to the largest inertia entry
constexpr double kMinInertiaRatio = 1e-12;  // smallest / largest principal moment

int check_timing(double duration, double fps) {
  if (!std::isfinite(duration) || duration < 0 || duration > kMaxDuration)
    return fail(HH_BAD_ARGUMENT, "sim.duration: must be in [0, 3600] s");
  if (!std::isfinite(fps) || fps <= 0 || fps > kMaxFps)
    return fail(HH_BAD_ARGUMENT, "sim.fps: must be in (0, 10000]");
  return HH_OK;
}

// Validates params and fills the body, the initial state and the run settings.
int read_params(const double* p, BodyParams& body, State& y, RunSettings& run) {
  static const char* names[] = {"body.mass", "body.inertia", "air.density", "air.wind",
                                "air.rotationalDrag", "gravity", "initial.position",
                                "initial.orientation", "initial.velocity",
                                "initial.angularVelocity", "sim.duration", "sim.dt", "sim.fps",
                                "sim.ground"};
  static const int starts[] = {0, 1, 10, 11, 14, 17, 20, 23, 27, 30, 33, 34, 35, 36, 37};
  for (int i = 0; i < 14; ++i)
    if (!all_finite(p + starts[i], starts[i + 1] - starts[i]))
      return fail(HH_BAD_ARGUMENT, std::string(names[i]) + ": not finite");

  if (p[0] <= 0) return fail(HH_BAD_ARGUMENT, "body.mass: must be > 0");
  const Mat3 inertia = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(p + 1);
  const double scale = inertia.cwiseAbs().maxCoeff();
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > kSymmetryTol * scale)
    return fail(HH_BAD_ARGUMENT, "body.inertia: not symmetric");
  body.inertia = 0.5 * (inertia + inertia.transpose());
  // Positive definite, and not so close to singular that I^-1 would be meaningless.
  const Vec3 eig = Eigen::SelfAdjointEigenSolver<Mat3>(body.inertia, Eigen::EigenvaluesOnly)
                       .eigenvalues();  // ascending
  if (!(eig[0] > kMinInertiaRatio * eig[2]))
    return fail(HH_BAD_ARGUMENT, "body.inertia: not positive definite");
  body.inertia_inv = body.inertia.inverse();
  body.mass = p[0];
  if (p[10] < 0) return fail(HH_BAD_ARGUMENT, "air.density: must be >= 0");
  body.density = p[10];
  body.wind = Vec3(p[11], p[12], p[13]);
  body.rotational_drag = Vec3(p[14], p[15], p[16]);
  if (body.rotational_drag.minCoeff() < 0)
    return fail(HH_BAD_ARGUMENT, "air.rotationalDrag: must be >= 0");
  body.gravity = Vec3(p[17], p[18], p[19]);

  y.x = Vec3(p[20], p[21], p[22]);
  y.q = Quat(p[23], p[24], p[25], p[26]);
  if (std::abs(y.q.norm() - 1) > 1e-6)
    return fail(HH_BAD_ARGUMENT, "initial.orientation: not a unit quaternion");
  y.q /= y.q.norm();
  y.v = Vec3(p[27], p[28], p[29]);
  if (y.v.norm() > kMaxSpeed)
    return fail(HH_BAD_ARGUMENT, "initial.velocity: faster than 1e3 m/s");
  y.w = Vec3(p[30], p[31], p[32]);

  if (int s = check_timing(p[33], p[35])) return s;
  run.duration = p[33];
  run.fps = p[35];
  run.dt = p[34];
  if (run.dt < kMinDt || run.dt > 1) return fail(HH_BAD_ARGUMENT, "sim.dt: must be in [1e-7, 1] s");
  const double steps =
      double(frame_intervals(run.duration, run.fps)) * steps_per_frame(run.fps, run.dt);
  if (steps > kMaxSteps)
    return fail(HH_BAD_ARGUMENT, "sim.dt: more than 1e8 steps in sim.duration");
  run.ground = p[36];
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
  if (check_timing(duration, fps)) return 0;
  return int(frame_intervals(duration, fps) + 1);
}

int hh_simulate(const double* params, int degree, const double* force_coeffs,
                const double* torque_coeffs, const double* vertices, int n_vertices, int mode,
                double* frames, int max_frames, int* frame_count, int* end) {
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

  RunResult result;
  if (mode == HH_SIM_FAST && degree > kExactUpToDegree) {
    result = simulate(body, initial, run, table_for(degree, force_coeffs, torque_coeffs), frames);
  } else {
    ExactFields exact(degree, force_coeffs, torque_coeffs);
    result = simulate(body, initial, run, exact, frames);
  }
  *frame_count = result.frames;
  *end = int(result.end);
  return HH_OK;
}

}  // extern "C"
