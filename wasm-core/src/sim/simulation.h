// One run of the falling body (model.md, "Rigid-body motion"), frame by frame.
//   Steps: h = (1/fps) / n, n = ceil((1/fps) / dt - 1e-9), so that every frame time
//   t_k = k / fps, k = 0 ... floor(duration fps + 1e-6), falls exactly on a step.
//   Each frame holds the state and the loads at t_k (formats.md, CSV order).
//   Ends: `duration` at the last frame time; `ground` when the lowest point (the lowest
//   body-frame vertex taken to world, x + R(q) p, or the centre of mass without vertices)
//   reaches y = ground; `diverged` when a step gives a non-finite value or a speed above
//   1e3 m/s, or a frame's loads are not finite (the frames before it are kept); the result
//   then says which and at what time (divergence_note).
//   Time: the step from t_k + s h is integrated with the loads at the RK4 stage times
//   t_k + s h, + h/2, + h (the wind depends on time where there are gusts).
//   Ground contact within a step [t, t + h] from y: the contact time is the root tau of
//     g(tau) = lowest(RK4 step of size tau from y) - ground,   g(0) > 0 >= g(h),
//   found by the Illinois variant of regula falsi (bracketed, superlinear) to
//   |g| <= 1e-10 m; the last frame is that partial step's state at t + tau, so its lowest
//   point is at the ground to 1e-10 m and it follows the same RK4 polynomial as the step.
//   A body whose lowest point starts at or below the ground gives one frame, `ground`.
//   A contact that begins and ends within one step (a vertex dipping below and back) is
//   not seen.
//   Settling (run.settle): each RK4 step is followed by ContactSolver::resolve (contact.h):
//   impulses and a projection out of the ground and the set; a start below a surface is
//   projected out first. Frames hold the state after the contact solve. Ends: `rest` at the
//   first frame time at which the RestClock has been still for kRestTime, else `duration`
//   (or `diverged`); never `ground`.
#pragma once

#include <string>

#include "sim/contact.h"
#include "sim/dynamics.h"
#include "sim/frame_layout.h"

namespace hedgehog {

enum class RunEnd { kDuration = 0, kGround = 1, kDiverged = 2, kRest = 3 };

constexpr int kFrameValues = HH_FRAME_VALUES;  // generated from web/design/trajectory.ts
constexpr double kMaxSpeed = 1e3;      // m/s: faster is `diverged`
constexpr double kContactTol = 1e-10;  // m: the contact frame's lowest point vs the ground

struct RunSettings {
  double duration = 10;  // s
  double dt = 0.001;     // s, the largest step
  double fps = 60;
  double ground = 0;                // height of the ground plane y = ground
  const double* vertices = nullptr;  // body-frame points for ground contact, n x 3
  int vertex_count = 0;
  // sim.contact "settle" (contact.h): the vertices' contact hull meets the ground and `set`
  // (not owned, may be null) with `material`, and the run ends kRest once at rest (RestClock)
  // or at its duration; false: "stop", the first contact ends the run (kGround, above).
  bool settle = false;
  ContactMaterial material;
  const StaticMesh* set = nullptr;
};

// Why a run ended `diverged`.
enum class Divergence { kNone = 0, kNonFiniteState, kTooFast, kNonFiniteLoads };

struct RunResult {
  int frames = 0;
  RunEnd end = RunEnd::kDuration;
  Divergence why = Divergence::kNone;
  double diverged_at = 0;  // s: the time of the first bad state (or frame)
  double speed = 0;        // m/s at that time, where why is kTooFast
};

// "" unless the run diverged; else e.g. "diverged at t = 1.234 s: speed 1.2e+03 m/s above
// 1e3 m/s".
std::string divergence_note(const RunResult& result);

// n, the steps between two frames.
long steps_per_frame(double fps, double dt);
// The last frame index: frames t_k = k / fps for k = 0 ... frame_intervals.
long frame_intervals(double duration, double fps);

// Writes at most frame_intervals + 1 frames of kFrameValues doubles to frames.
RunResult simulate(const BodyParams& body, const State& initial, const RunSettings& run,
                   CoefficientFields& fields, double* frames);

}  // namespace hedgehog
