// The run loop: RK4 steps, frames on steps, ground contact and divergence (see the header).
#include "sim/simulation.h"

#include <algorithm>
#include <cmath>

#include "sim/ground_contact.h"

namespace hedgehog {

long steps_per_frame(double fps, double dt) {
  return std::max(1L, long(std::ceil((1.0 / fps) / dt - 1e-9)));
}

long frame_intervals(double duration, double fps) {
  return long(std::floor(duration * fps + 1e-6));
}

namespace {

bool state_ok(const State& y) {
  return y.x.allFinite() && y.v.allFinite() && y.q.allFinite() && y.w.allFinite() &&
         y.v.norm() <= kMaxSpeed;
}

// Writes one frame (formats.md order); false (and nothing written) if a value is not finite.
bool write_frame(double t, const State& y, const Loads& l, double* out) {
  if (!state_ok(y) || !l.force.allFinite() || !l.torque.allFinite() ||
      !l.direction.allFinite())
    return false;
  out[0] = t;
  const auto put = [&](int at, const auto& v) {
    for (int i = 0; i < int(v.size()); ++i) out[at + i] = v[i];
  };
  put(1, y.x);
  put(4, y.q);
  put(8, y.v);
  put(11, y.w);
  put(14, l.direction);
  put(17, l.force);
  put(20, l.torque);
  return true;
}

}  // namespace

RunResult simulate(const BodyParams& body, const State& initial, const RunSettings& run,
                   CoefficientFields& fields, double* frames) {
  const long last = frame_intervals(run.duration, run.fps);
  const long n = steps_per_frame(run.fps, run.dt);
  const double h = (1.0 / run.fps) / double(n);
  const LowestPoint lowest(run.vertices, run.vertex_count);

  RunResult result;
  const auto emit = [&](double t, const State& y, const Loads& l) {
    if (!write_frame(t, y, l, frames + std::size_t(result.frames) * kFrameValues))
      return false;
    ++result.frames;
    return true;
  };
  const auto finish = [&](RunEnd end) {
    result.end = end;
    return result;
  };

  State y = initial;
  Loads loads;
  State k1 = state_rate(body, y, fields, &loads);
  if (lowest(y) <= run.ground)
    return finish(emit(0, y, loads) ? RunEnd::kGround : RunEnd::kDiverged);

  for (long k = 0;; ++k) {
    // y is the state at t_k = k / fps; k1 and loads are its rate and loads.
    const double tk = double(k) / run.fps;
    if (!emit(tk, y, loads)) return finish(RunEnd::kDiverged);
    if (k == last) return finish(RunEnd::kDuration);
    for (long s = 0; s < n; ++s) {
      if (s > 0) k1 = state_rate(body, y, fields);
      const State next = rk4_step(body, y, k1, h, fields);
      if (!state_ok(next)) return finish(RunEnd::kDiverged);
      if (lowest.may_touch(next, run.ground)) {
        const double gap = lowest(next) - run.ground;
        if (gap <= 0) {
          const double tau = contact_time(body, y, k1, h, gap, lowest, run.ground,
                                          kContactTol, fields);
          const State at = tau == h ? next : rk4_step(body, y, k1, tau, fields);
          Loads contact;
          state_rate(body, at, fields, &contact);
          return finish(emit(tk + double(s) * h + tau, at, contact) ? RunEnd::kGround
                                                                     : RunEnd::kDiverged);
        }
      }
      y = next;
    }
    k1 = state_rate(body, y, fields, &loads);
  }
}

}  // namespace hedgehog
