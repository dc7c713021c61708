// The run loop: RK4 steps, frames on steps, ground contact and divergence (see the header).
#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/contact.h"
#include "sim/ground_contact.h"

namespace hedgehog {

long steps_per_frame(double fps, double dt) {
  return std::max(1L, long(std::ceil((1.0 / fps) / dt - 1e-9)));
}

long frame_intervals(double duration, double fps) {
  return long(std::floor(duration * fps + 1e-6));
}

namespace {

Divergence state_check(const State& y) {
  if (!(y.x.allFinite() && y.v.allFinite() && y.q.allFinite() && y.w.allFinite()))
    return Divergence::kNonFiniteState;
  return y.v.norm() <= kMaxSpeed ? Divergence::kNone : Divergence::kTooFast;
}

Divergence frame_check(const State& y, const Loads& l) {
  const Divergence d = state_check(y);
  if (d != Divergence::kNone) return d;
  if (!l.force.allFinite() || !l.torque.allFinite() || !l.direction.allFinite())
    return Divergence::kNonFiniteLoads;
  return Divergence::kNone;
}

// Writes one frame (sim/frame_layout.h, formats.md order) of a state that passed frame_check.
void write_frame(double t, const State& y, const Loads& l, double* out) {
  out[HH_FRAME_T] = t;
  const auto put = [&](int at, const auto& v) {
    for (int i = 0; i < int(v.size()); ++i) out[at + i] = v[i];
  };
  put(HH_FRAME_POSITION, y.x);
  put(HH_FRAME_ORIENTATION, y.q);
  put(HH_FRAME_VELOCITY, y.v);
  put(HH_FRAME_ANGULAR_VELOCITY, y.w);
  put(HH_FRAME_WIND_DIRECTION, l.direction);
  put(HH_FRAME_FORCE, l.force);
  put(HH_FRAME_TORQUE, l.torque);
}

// The frames of a run and how it ended (the settling loop's bookkeeping).
struct FrameSink {
  double* frames;
  RunResult result;
  bool emit(double t, const State& y, const Loads& l) {
    const Divergence why = frame_check(y, l);
    if (why != Divergence::kNone) return diverged(why, t, y);
    write_frame(t, y, l, frames + std::size_t(result.frames) * kFrameValues);
    ++result.frames;
    return true;
  }
  bool diverged(Divergence why, double t, const State& y) {
    result.why = why;
    result.diverged_at = t;
    result.speed = y.v.norm();
    return false;
  }
  RunResult finish(RunEnd end) {
    result.end = end;
    return result;
  }
};

// sim.contact "settle": RK4 steps, each followed by the contact solve (see the header).
RunResult simulate_settling(const BodyParams& body, const State& initial, const RunSettings& run,
                            CoefficientFields& fields, double* frames) {
  const long last = frame_intervals(run.duration, run.fps);
  const long n = steps_per_frame(run.fps, run.dt);
  const double h = (1.0 / run.fps) / double(n);
  ContactSolver contact(build_contact_hull(run.vertices, run.vertex_count),
                        ContactSurfaces{run.ground, run.set}, run.material);
  const double radius = contact.hull().radius;
  RestClock rest;
  FrameSink sink{frames, {}};

  State y = initial;
  contact.project_out(body, y);
  Loads loads;
  State k1 = state_rate(body, 0, y, fields, &loads);
  for (long k = 0;; ++k) {
    const double tk = double(k) / run.fps;
    if (!sink.emit(tk, y, loads)) return sink.finish(RunEnd::kDiverged);
    if (k > 0 && rest.resting()) return sink.finish(RunEnd::kRest);
    if (k == last) return sink.finish(RunEnd::kDuration);
    for (long s = 0; s < n; ++s) {
      const double t = tk + double(s) * h;
      if (s > 0) k1 = state_rate(body, t, y, fields);
      State next = rk4_step(body, t, y, k1, h, fields);
      Divergence why = state_check(next);
      if (why == Divergence::kNone) {
        rest.step(contact.resolve(body, y, next, h), next, radius, h);
        why = state_check(next);
      }
      if (why != Divergence::kNone) {
        sink.diverged(why, t + h, next);
        return sink.finish(RunEnd::kDiverged);
      }
      y = next;
    }
    k1 = state_rate(body, double(k + 1) / run.fps, y, fields, &loads);
  }
}

}  // namespace

RunResult simulate(const BodyParams& body, const State& initial, const RunSettings& run,
                   CoefficientFields& fields, double* frames) {
  if (run.settle) return simulate_settling(body, initial, run, fields, frames);
  const long last = frame_intervals(run.duration, run.fps);
  const long n = steps_per_frame(run.fps, run.dt);
  const double h = (1.0 / run.fps) / double(n);
  const LowestPoint lowest(run.vertices, run.vertex_count);

  RunResult result;
  const auto diverged = [&](Divergence why, double t, const State& y) {
    result.why = why;
    result.diverged_at = t;
    result.speed = y.v.norm();
  };
  const auto emit = [&](double t, const State& y, const Loads& l) {
    const Divergence why = frame_check(y, l);
    if (why != Divergence::kNone) {
      diverged(why, t, y);
      return false;
    }
    write_frame(t, y, l, frames + std::size_t(result.frames) * kFrameValues);
    ++result.frames;
    return true;
  };
  const auto finish = [&](RunEnd end) {
    result.end = end;
    return result;
  };

  State y = initial;
  Loads loads;
  State k1 = state_rate(body, 0, y, fields, &loads);
  if (lowest(y) <= run.ground)
    return finish(emit(0, y, loads) ? RunEnd::kGround : RunEnd::kDiverged);

  for (long k = 0;; ++k) {
    // y is the state at t_k = k / fps; k1 and loads are its rate and loads.
    const double tk = double(k) / run.fps;
    if (!emit(tk, y, loads)) return finish(RunEnd::kDiverged);
    if (k == last) return finish(RunEnd::kDuration);
    for (long s = 0; s < n; ++s) {
      const double t = tk + double(s) * h;
      if (s > 0) k1 = state_rate(body, t, y, fields);
      const State next = rk4_step(body, t, y, k1, h, fields);
      const Divergence why = state_check(next);
      if (why != Divergence::kNone) {
        diverged(why, t + h, next);
        return finish(RunEnd::kDiverged);
      }
      if (lowest.may_touch(next, run.ground)) {
        const double gap = lowest(next) - run.ground;
        if (gap <= 0) {
          const double tau = contact_time(body, t, y, k1, h, gap, lowest, run.ground,
                                          kContactTol, fields);
          const State at = tau == h ? next : rk4_step(body, t, y, k1, tau, fields);
          Loads contact;
          state_rate(body, t + tau, at, fields, &contact);
          return finish(emit(t + tau, at, contact) ? RunEnd::kGround : RunEnd::kDiverged);
        }
      }
      y = next;
    }
    k1 = state_rate(body, double(k + 1) / run.fps, y, fields, &loads);
  }
}

std::string divergence_note(const RunResult& result) {
  if (result.end != RunEnd::kDiverged) return "";
  char text[160];
  const char* what = "";
  switch (result.why) {
    case Divergence::kNonFiniteState:
      what = "a non-finite state (position, velocity, orientation or angular velocity)";
      break;
    case Divergence::kTooFast:
      std::snprintf(text, sizeof text, "speed %.4g m/s above 1e3 m/s", result.speed);
      what = text;
      break;
    case Divergence::kNonFiniteLoads:
      what = "non-finite aerodynamic loads (the coefficient fields gave NaN or infinity)";
      break;
    case Divergence::kNone:
      what = "unknown";
      break;
  }
  char note[320];
  std::snprintf(note, sizeof note, "diverged at t = %.6g s: %s", result.diverged_at, what);
  return note;
}

}  // namespace hedgehog
