// Simulation: the rigid-body motion of model.md through hh_simulate, against closed forms,
// conservation laws, the isotropic-fall vector, and the exact path for the fast one.
#include <doctest/doctest.h>

#include "vector_reader.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bindings/hedgehog_api.h"
#include "sim/field_table.h"
#include "sim/quaternion.h"
#include "sim/simulation.h"

using namespace hedgehog;

namespace {

using Vec = std::vector<double>;

// Offsets into one frame.
enum { kT = 0, kP = 1, kQ = 4, kV = 8, kW = 11, kD = 14, kF = 17, kTau = 20 };

const double kC1 = std::sqrt(3.0 / (4.0 * M_PI));  // Y_1,m = kC1 * (y, z, x)

struct Design {
  Vec params = Vec(HH_SIM_DEFAULTS, HH_SIM_DEFAULTS + HH_SIM_PARAMS);
  int degree = 2;
  Vec force, torque, vertices;

  Design() {
    set(HH_P_MASS, {0.01});
    set(HH_P_INERTIA, {1e-5, 0, 0, 0, 2e-5, 0, 0, 0, 3e-5});
    set(HH_P_DENSITY, {1.225});
    set(HH_P_GRAVITY, {0, -9.81, 0});
    set(HH_P_POSITION, {0, 100, 0});
    set(HH_P_ORIENTATION, {0, 0, 0, 1});
    set(HH_P_DURATION, {2});
    set(HH_P_DT, {1e-3});
    set(HH_P_FPS, {60});
    set_degree(2);
  }
  void set(int at, std::initializer_list<double> values) {
    std::copy(values.begin(), values.end(), params.begin() + at);
  }
  void set_degree(int n) {
    degree = n;
    force.assign(3 * std::size_t(n + 1) * (n + 1), 0.0);
    torque = force;
  }
  // c_F(d) = k d: Y_1,-1, Y_1,0, Y_1,1 carry the y, z, x components.
  void isotropic_drag(double k) {
    force[3 * 1 + 1] = force[3 * 2 + 2] = force[3 * 3 + 0] = k / kC1;
  }
};

struct Run {
  Vec frames;
  int count = 0, end = -1;
  const double* frame(int i) const { return frames.data() + std::size_t(i) * HH_FRAME_VALUES; }
  const double* last() const { return frame(count - 1); }
};

Run simulate_design(const Design& d, int mode = HH_SIM_EXACT) {
  Run r;
  const int max = hh_sim_max_frames(d.params[HH_P_DURATION], d.params[HH_P_FPS]);
  REQUIRE(max > 0);
  r.frames.assign(std::size_t(max) * HH_FRAME_VALUES, 0.0);
  const int n = int(d.vertices.size() / 3);
  const int status =
      hh_simulate(d.params.data(), d.degree, d.force.data(), d.torque.data(),
                  n ? d.vertices.data() : nullptr, n, mode, r.frames.data(), max, &r.count, &r.end);
  INFO(hh_last_error());
  REQUIRE(status == HH_OK);
  REQUIRE(r.count >= 1);
  return r;
}

Vec3 vec3(const double* p) { return Vec3(p[0], p[1], p[2]); }
Quat quat(const double* p) { return Quat(p[0], p[1], p[2], p[3]); }
Mat3 inertia_of(const Design& d) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d.params.data() + HH_P_INERTIA);
}

// A field of all degrees with the spectrum of a fitted shape: smooth drag k d plus random
// detail whose amplitude per degree falls like 1 / (l + 1), and a random torque field.
void detailed_fields(Design& d, int n, double k, double torque_scale, unsigned seed) {
  d.set_degree(n);
  d.isotropic_drag(k);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  for (int l = 1; l <= n; ++l)
    for (int m = -l; m <= l; ++m) {
      const int i = l * l + l + m;
      const double a = 1.0 / ((l + 1) * std::sqrt(2.0 * l + 1.0));
      for (int c = 0; c < 3; ++c) {
        d.force[3 * i + c] += 0.3 * k / kC1 * a * g(rng);
        d.torque[3 * i + c] = torque_scale * a * g(rng);
      }
    }
}

using hedgehog_test::json_numbers;

}  // namespace

TEST_CASE("sim: a body with no aerodynamic field falls as a free parabola") {
  Design d;
  d.set(HH_P_VELOCITY, {1, 2, -0.5});
  const Run r = simulate_design(d);
  CHECK(r.end == HH_END_DURATION);
  CHECK(r.count == 121);
  double worst = 0;
  for (int i = 0; i < r.count; ++i) {
    const double* f = r.frame(i);
    const double t = f[kT];
    const Vec3 x = Vec3(0, 100, 0) + t * Vec3(1, 2, -0.5) + 0.5 * t * t * Vec3(0, -9.81, 0);
    worst = std::max(worst, (vec3(f + kP) - x).norm());
    CHECK(vec3(f + kF).norm() == 0);
  }
  CHECK(worst < 1e-11);  // RK4 integrates a quadratic exactly
}

TEST_CASE("sim: isotropic drag reaches the analytic terminal speed sqrt(2mg/(rho k)) within 1%") {
  for (int mode : {HH_SIM_EXACT, HH_SIM_FAST}) {
    Design d;
    d.set_degree(30);  // FAST uses the direction table at this degree
    const double k = 0.01, m = 0.01;
    d.isotropic_drag(k);
    d.set(HH_P_DURATION, {10});
    d.set(HH_P_POSITION, {0, 1000, 0});
    d.set(HH_P_ANGULAR_VELOCITY, {3, -1, 2});
    const Run r = simulate_design(d, mode);
    CAPTURE(mode);
    REQUIRE(r.end == HH_END_DURATION);
    const double terminal = std::sqrt(2 * m * 9.81 / (1.225 * k));
    const double speed = vec3(r.last() + kV).norm();
    CHECK(std::abs(speed - terminal) < 0.01 * terminal);
    CHECK(std::abs(speed - terminal) < 1e-6 * terminal);  // 25 time constants: converged
    // At terminal speed the drag holds the weight: f = m g up.
    CHECK((vec3(r.last() + kF) - Vec3(0, m * 9.81, 0)).norm() < 1e-6 * m * 9.81);
  }
}

TEST_CASE("sim: the isotropic-fall vector (scipy DOP853) is reproduced to 1e-6 m") {
  const std::string text = hedgehog_test::read_text(HEDGEHOG_VECTORS_DIR "/isotropic_fall.json");
  Design d;
  d.set_degree(int(json_numbers(text, "degree")[0]));
  const Vec inertia = json_numbers(text, "inertia");
  std::copy(inertia.begin(), inertia.end(), d.params.begin() + HH_P_INERTIA);
  const std::pair<int, const char*> keys[] = {
      {HH_P_MASS, "mass"},         {HH_P_DENSITY, "density"},    {HH_P_WIND, "wind"},
      {HH_P_ROTATIONAL_DRAG, "rotationalDrag"}, {HH_P_GRAVITY, "gravity"}, {HH_P_POSITION, "position"},
      {HH_P_ORIENTATION, "orientation"}, {HH_P_VELOCITY, "velocity"}, {HH_P_ANGULAR_VELOCITY, "angularVelocity"},
      {HH_P_DURATION, "duration"}, {HH_P_DT, "dt"},              {HH_P_FPS, "fps"},
      {HH_P_GROUND, "ground"}};
  for (const auto& [at, key] : keys) {
    const Vec v = json_numbers(text, key);
    std::copy(v.begin(), v.end(), d.params.begin() + at);
  }
  d.force = json_numbers(text, "coefficients", 0);
  d.torque = json_numbers(text, "coefficients", 1);
  REQUIRE(d.force.size() == 3 * 961u);
  REQUIRE(d.torque.size() == 3 * 961u);
  const Vec states = json_numbers(text, "states");
  REQUIRE(states.size() % 8 == 0);
  for (int mode : {HH_SIM_EXACT, HH_SIM_FAST}) {
    const Run r = simulate_design(d, mode);
    CAPTURE(mode);
    CHECK(r.end == HH_END_DURATION);
    double worst_position = 0, worst_orientation = 0;
    for (std::size_t s = 0; s < states.size(); s += 8) {
      const int i = int(std::lround(states[s] * d.params[HH_P_FPS]));
      REQUIRE(i < r.count);
      const double* f = r.frame(i);
      CHECK(f[kT] == doctest::Approx(states[s]).epsilon(1e-15));
      worst_position = std::max(worst_position, (vec3(f + kP) - vec3(&states[s + 1])).norm());
      worst_orientation =
          std::max(worst_orientation, quat_distance(quat(f + kQ), quat(&states[s + 4])));
    }
    CHECK(worst_position < 1e-6);
    CHECK(worst_orientation < 1e-6);
  }
}

TEST_CASE("sim: a spinning body with pure rotational drag spins down as 1 / (1 + t / t0)") {
  // About a principal axis: I w' = -1/2 rho c w^2, so w(t) = w0 / (1 + rho c w0 t / (2 I)).
  Design d;
  d.set(HH_P_GRAVITY, {0, 0, 0});
  d.set(HH_P_ROTATIONAL_DRAG, {0, 0, 4e-6});
  d.set(HH_P_ANGULAR_VELOCITY, {0, 0, 20});
  d.set(HH_P_DURATION, {5});
  const Run r = simulate_design(d);
  const double i3 = 3e-5, c = 4e-6, w0 = 20;
  double worst = 0, previous = w0 + 1;
  for (int i = 0; i < r.count; ++i) {
    const double* f = r.frame(i);
    const double w = w0 / (1 + 1.225 * c * w0 * f[kT] / (2 * i3));
    worst = std::max(worst, std::abs(f[kW + 2] - w) / w);
    CHECK(f[kW + 2] < previous);
    previous = f[kW + 2];
    CHECK(f[kTau + 2] == doctest::Approx(-0.5 * 1.225 * c * f[kW + 2] * f[kW + 2]));
  }
  CHECK(worst < 1e-9);
  CHECK(r.last()[kW + 2] < 0.25 * w0);
}

TEST_CASE("sim: a torque-free asymmetric body conserves angular momentum and energy") {
  Design d;
  // A full (non-diagonal) inertia tensor: diag(1, 2, 3.5) 1e-5 in a rotated frame.
  const Mat3 rot = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Mat3 inertia = rot * Vec3(1e-5, 2e-5, 3.5e-5).asDiagonal() * rot.transpose();
  for (int i = 0; i < 9; ++i) d.params[HH_P_INERTIA + i] = inertia(i / 3, i % 3);
  d.set(HH_P_GRAVITY, {0, 0, 0});
  d.set(HH_P_ANGULAR_VELOCITY, {4, 6, -3});
  d.set(HH_P_DURATION, {10});
  const Run r = simulate_design(d);
  REQUIRE(r.end == HH_END_DURATION);
  const auto momentum = [&](const double* f) {
    return Vec3(rotation_matrix(quat(f + kQ)) * (inertia * vec3(f + kW)));
  };
  const auto energy = [&](const double* f) {
    return 0.5 * vec3(f + kW).dot(inertia * vec3(f + kW));
  };
  const Vec3 l0 = momentum(r.frame(0));
  const double e0 = energy(r.frame(0));
  double worst_l = 0, worst_e = 0;
  for (int i = 0; i < r.count; ++i) {
    worst_l = std::max(worst_l, (momentum(r.frame(i)) - l0).norm() / l0.norm());
    worst_e = std::max(worst_e, std::abs(energy(r.frame(i)) - e0) / e0);
  }
  MESSAGE("torque-free drift over 10 s: momentum " << worst_l << ", energy " << worst_e);
  CHECK(worst_l < 1e-8);
  CHECK(worst_e < 1e-8);
  // The body really tumbles (the spin is not about a principal axis).
  CHECK((vec3(r.last() + kW) - vec3(r.frame(0) + kW)).norm() > 1);
}

TEST_CASE("sim: the fall ends at the ground contact with the lowest vertex at y = ground") {
  Design d;
  d.set_degree(30);
  d.isotropic_drag(0.01);
  d.torque[3 * 2 + 0] = 1e-5;  // some torque so that the box tumbles
  d.set(HH_P_POSITION, {0, 3, 0});
  d.set(HH_P_ANGULAR_VELOCITY, {2, 5, -1});
  d.set(HH_P_GROUND, {0.5});
  d.set(HH_P_DURATION, {10});
  d.vertices = {-0.1, -0.05, -0.2, 0.1, -0.05, -0.2, -0.1, 0.05, -0.2, 0.1, 0.05, -0.2,
                -0.1, -0.05, 0.2,  0.1, -0.05, 0.2,  -0.1, 0.05, 0.2,  0.1, 0.05, 0.2};
  const auto lowest = [&](const double* f) {
    const Mat3 r = rotation_matrix(quat(f + kQ));
    double low = INFINITY;
    for (std::size_t i = 0; i < d.vertices.size(); i += 3)
      low = std::min(low, f[kP + 1] + (r * vec3(&d.vertices[i]))[1]);
    return low;
  };
  for (int mode : {HH_SIM_EXACT, HH_SIM_FAST}) {
    CAPTURE(mode);
    const Run r = simulate_design(d, mode);
    REQUIRE(r.end == HH_END_GROUND);
    REQUIRE(r.count >= 2);
    CHECK(std::abs(lowest(r.last()) - 0.5) < 1e-9);
    for (int i = 0; i + 1 < r.count; ++i) CHECK(lowest(r.frame(i)) > 0.5);
    const double before = r.frame(r.count - 2)[kT];
    CHECK(r.last()[kT] > before);
    CHECK(r.last()[kT] <= before + 1 / 60.0 + 1e-12);
    CHECK(r.last()[kP + 1] > 0.5);  // the centre is above the lowest vertex
  }
}

TEST_CASE("sim: without a mesh the centre of mass lands at the free-fall time sqrt(2 h / g)") {
  Design d;
  d.set(HH_P_POSITION, {0, 2, 0});
  d.set(HH_P_GROUND, {-0.5});
  const Run r = simulate_design(d);
  REQUIRE(r.end == HH_END_GROUND);
  CHECK(r.last()[kT] == doctest::Approx(std::sqrt(2 * 2.5 / 9.81)).epsilon(1e-10));
  CHECK(r.last()[kP + 1] == doctest::Approx(-0.5).epsilon(1e-10));
  CHECK(r.count == int(std::floor(std::sqrt(2 * 2.5 / 9.81) * 60)) + 2);
}

TEST_CASE("sim: a body that starts at or below the ground gives one frame, ended at the ground") {
  Design d;
  d.set(HH_P_POSITION, {0, -1, 0});
  const Run r = simulate_design(d);
  CHECK(r.end == HH_END_GROUND);
  CHECK(r.count == 1);
  CHECK(r.frame(0)[kT] == 0);
  CHECK(r.frame(0)[kP + 1] == -1);
}

TEST_CASE("sim: a non-finite field value ends the run as diverged with the frames before it") {
  // A field that turns NaN after some evaluations, through the simulation's own interface.
  struct FailingField : CoefficientFields {
    int calls = 0;
    void eval(const Vec3& d, double out[6]) override {
      const double v = ++calls > 2000 ? NAN : 1.0;
      for (int c = 0; c < 3; ++c) out[c] = 0.01 * d[c] * v, out[3 + c] = 0;
    }
  };
  BodyParams body;
  body.mass = 0.01;
  State start;
  start.x = Vec3(0, 100, 0);
  RunSettings run;
  run.duration = 2;
  Vec frames(std::size_t(frame_intervals(2, 60) + 1) * kFrameValues, 0.0);
  FailingField field;
  const RunResult r = simulate(body, start, run, field, frames.data());
  CHECK(r.end == RunEnd::kDiverged);
  CHECK(r.frames > 1);
  CHECK(r.frames < 60);  // 2000 evaluations are about 30 frames
  for (int i = 0; i < r.frames * kFrameValues; ++i) CHECK(std::isfinite(frames[i]));

  // Through the API: a field so strong that the speed passes 1e3 m/s.
  Design d;
  d.force[3 * 0 + 1] = 1e12;
  const Run api = simulate_design(d);
  CHECK(api.end == HH_END_DIVERGED);
  CHECK(api.count >= 1);
  CHECK(api.count < 121);
  for (int i = 0; i < api.count; ++i) CHECK(vec3(api.frame(i) + kV).norm() <= 1e3);
}

TEST_CASE("sim: the fast path matches a 1e-5 s exact run within 1 mm and 0.001 over the first "
          "second") {
  // A detailed N = 30 field with a tumbling start; FAST at the default 1 ms steps against
  // EXACT at 1e-5 s (the definition integrated much more finely).
  Design d;
  detailed_fields(d, 30, 0.01, 2e-5, 5);
  d.set(HH_P_DURATION, {1});
  d.set(HH_P_ORIENTATION, {0.2, 0.1, 0.0, 0.9746794344808963});
  d.set(HH_P_ANGULAR_VELOCITY, {4, -6, 3});
  d.set(HH_P_ROTATIONAL_DRAG, {1e-7, 1e-7, 1e-7});
  const Run fast = simulate_design(d, HH_SIM_FAST);
  d.set(HH_P_DT, {1e-5});
  const Run exact = simulate_design(d, HH_SIM_EXACT);
  REQUIRE(fast.end == HH_END_DURATION);
  REQUIRE(exact.end == HH_END_DURATION);
  REQUIRE(fast.count == exact.count);
  double worst_position = 0, worst_orientation = 0, turned = 0;
  for (int i = 0; i < fast.count; ++i) {
    worst_position =
        std::max(worst_position, (vec3(fast.frame(i) + kP) - vec3(exact.frame(i) + kP)).norm());
    worst_orientation = std::max(
        worst_orientation, quat_distance(quat(fast.frame(i) + kQ), quat(exact.frame(i) + kQ)));
    turned = std::max(turned, quat_distance(quat(exact.frame(i) + kQ), quat_identity()));
  }
  MESSAGE("fast vs exact over 1 s: position " << worst_position << " m, orientation "
                                              << worst_orientation);
  CHECK(worst_position < 1e-3);
  CHECK(worst_orientation < 1e-3);
  CHECK(worst_position < 1e-4);  // the margin the table was sized for
  CHECK(worst_orientation < 1e-4);
  CHECK(turned > 0.5);  // it did tumble
}

TEST_CASE("sim: the direction table matches the exact fields to 5e-4 of their largest value") {
  // The worst case for interpolation: equal energy in every degree up to N.
  for (int n : {8, 30}) {
    const int k = (n + 1) * (n + 1);
    std::mt19937_64 rng(n);
    std::normal_distribution<double> g;
    Vec force(3 * k), torque(3 * k);
    for (int i = 0; i < k; ++i) {
      const double a = 1 / std::sqrt(2.0 * int(std::sqrt(double(i))) + 1);
      for (int c = 0; c < 3; ++c) force[3 * i + c] = a * g(rng), torque[3 * i + c] = a * g(rng);
    }
    ExactFields exact(n, force.data(), torque.data());
    FieldTable table(n, force.data(), torque.data(), default_table_rows(n));
    double largest = 0, worst = 0;
    for (int t = 0; t < 5000; ++t) {
      // Random directions, and the poles and the phi = 0 seam where the grid wraps.
      Vec3 dir = t < 4 ? Vec3(0, t % 2 ? 1e-12 : 0, t < 2 ? 1 : -1)
                       : Vec3(g(rng), t % 7 ? g(rng) : 0.0, g(rng));
      dir.normalize();
      double a[6], b[6];
      exact.eval(dir, a);
      table.eval(dir, b);
      for (int c = 0; c < 6; ++c) {
        largest = std::max(largest, std::abs(a[c]));
        worst = std::max(worst, std::abs(a[c] - b[c]));
      }
    }
    CAPTURE(n);
    CHECK(worst < 5e-4 * largest);
  }
}

TEST_CASE("sim: the step count keeps frames exactly on steps") {
  CHECK(steps_per_frame(60, 1e-3) == 17);  // h = 0.98 ms <= dt
  CHECK(steps_per_frame(100, 1e-3) == 10);
  CHECK(steps_per_frame(25, 1.0 / (25 * 17)) == 17);  // (1/25)/dt is 17.000000000000004
  CHECK(steps_per_frame(60, 0.1) == 1);  // dt longer than a frame: one step per frame
  CHECK(frame_intervals(10, 60) == 600);
  CHECK(frame_intervals(4.1, 60) == 246);  // 4.1 * 60 is 245.99999999999997
  CHECK(frame_intervals(1.01, 60) == 60);

  // fps 100 and 50 with dt = 1 ms both step by exactly 1 ms: the states they share agree.
  Design d;
  detailed_fields(d, 6, 0.01, 1e-5, 2);
  d.set(HH_P_ANGULAR_VELOCITY, {1, 2, 3});
  d.set(HH_P_FPS, {100});
  const Run r100 = simulate_design(d);
  d.set(HH_P_FPS, {50});
  const Run r50 = simulate_design(d);
  REQUIRE(r100.count == 201);
  REQUIRE(r50.count == 101);
  for (int i = 0; i < r50.count; ++i) {
    CHECK(r50.frame(i)[kT] == double(i) / 50);
    CHECK(r100.frame(2 * i)[kT] == double(2 * i) / 100);
    for (int c = 1; c < HH_FRAME_VALUES; ++c)
      CHECK(r50.frame(i)[c] == doctest::Approx(r100.frame(2 * i)[c]).epsilon(1e-12));
  }
}

TEST_CASE("sim: each frame holds its state's loads, and at rest the wind direction is 'up'") {
  Design d;
  d.isotropic_drag(0.01);
  d.torque[3 * 0 + 2] = 2e-4;  // c_T = (0, 0, 2e-4 Y_00): a constant torque coefficient
  d.set(HH_P_ROTATIONAL_DRAG, {1e-6, 2e-6, 3e-6});
  d.set(HH_P_WIND, {1, 0, 0.5});
  d.set(HH_P_ORIENTATION, {0, 0, std::sin(0.3), std::cos(0.3)});
  d.set(HH_P_ANGULAR_VELOCITY, {1, -2, 0.5});
  d.set(HH_P_VELOCITY, {1, 0, 0.5});  // moving with the wind: no air speed at t = 0
  const Run r = simulate_design(d);
  {
    const double* f = r.frame(0);
    const Vec3 up_in_body = rotation_matrix(quat(f + kQ)).transpose() * Vec3(0, 1, 0);
    CHECK((vec3(f + kD) - up_in_body).norm() < 1e-15);
    CHECK(vec3(f + kF).norm() == 0);
    const Vec3 w = vec3(f + kW);
    const Vec3 drag = -0.5 * 1.225 * w.norm() * Vec3(1e-6, 2e-6, 3e-6).cwiseProduct(w);
    CHECK((vec3(f + kTau) - drag).norm() < 1e-15);
  }
  const double* f = r.frame(30);
  const Mat3 rot = rotation_matrix(quat(f + kQ));
  const Vec3 ub = rot.transpose() * (Vec3(1, 0, 0.5) - vec3(f + kV));
  const double s = ub.norm(), q = 0.5 * 1.225 * s * s;
  CHECK((vec3(f + kD) - ub / s).norm() < 1e-14);
  CHECK((vec3(f + kF) - rot * (q * 0.01 * ub / s)).norm() < 1e-12 * q);
  const Vec3 w = vec3(f + kW);
  const Vec3 torque = q * Vec3(0, 0, 2e-4 * 0.5 / std::sqrt(M_PI)) -
                      0.5 * 1.225 * w.norm() * Vec3(1e-6, 2e-6, 3e-6).cwiseProduct(w);
  CHECK((vec3(f + kTau) - torque).norm() < 1e-12 * torque.norm());
}

TEST_CASE("sim: FAST gives the same frames for the same fields, whatever ran before") {
  Design a, b;
  detailed_fields(a, 20, 0.01, 1e-5, 8);
  detailed_fields(b, 20, 0.01, 1e-5, 9);
  a.set(HH_P_ANGULAR_VELOCITY, {2, 1, 3});
  b.params = a.params;
  const Run first = simulate_design(a, HH_SIM_FAST);
  const Run other = simulate_design(b, HH_SIM_FAST);
  const Run again = simulate_design(a, HH_SIM_FAST);
  REQUIRE(first.count == again.count);
  CHECK(first.frames == again.frames);
  CHECK(first.frames != other.frames);
}

TEST_CASE("sim: hh_sim_max_frames counts the frames of a run and refuses bad timing") {
  CHECK(hh_sim_max_frames(10, 60) == 601);
  CHECK(hh_sim_max_frames(1e-3, 60) == 1);
  CHECK(hh_sim_max_frames(0, 60) == 0);  // sim.duration is in (0, 3600] s
  CHECK(hh_sim_max_frames(1.01, 60) == 61);
  CHECK(hh_sim_max_frames(-1, 60) == 0);
  CHECK(hh_sim_max_frames(1, 0) == 0);
  CHECK(hh_sim_max_frames(NAN, 60) == 0);
  CHECK(std::string(hh_last_error()).find("fps") == std::string::npos);
  CHECK(std::string(hh_last_error()).find("duration") != std::string::npos);
}

TEST_CASE("sim: bad inputs are refused with a message naming them, and nothing is written") {
  struct Case {
    const char* message;
    void (*change)(Design&);
  };
  const Case cases[] = {
      {"mass", [](Design& d) { d.params[HH_P_MASS] = 0; }},
      {"mass", [](Design& d) { d.params[HH_P_MASS] = NAN; }},
      {"body.inertia: [1e-05, 1e-06, 0, 0, 2e-05, 0, 0, 0, 3e-05] is not symmetric", [](Design& d) { d.params[HH_P_INERTIA + 1] = 1e-6; }},
      {"body.inertia: principal values", [](Design& d) { d.params[HH_P_INERTIA + 8] = -3e-5; }},
      {"body.inertia: principal values",
       [](Design& d) { std::fill_n(d.params.begin() + HH_P_INERTIA, 9, 0.0); }},
      {"air.density", [](Design& d) { d.params[HH_P_DENSITY] = -1; }},
      {"air.wind", [](Design& d) { d.params[HH_P_WIND + 2] = INFINITY; }},
      {"air.rotationalDrag", [](Design& d) { d.params[HH_P_ROTATIONAL_DRAG] = -1e-6; }},
      {"gravity", [](Design& d) { d.params[HH_P_GRAVITY] = NAN; }},
      {"initial.orientation", [](Design& d) { d.params[HH_P_ORIENTATION + 3] = 2; }},
      {"initial.velocity", [](Design& d) { d.params[HH_P_VELOCITY] = 2e3; }},
      {"initial.angularVelocity", [](Design& d) { d.params[HH_P_ANGULAR_VELOCITY] = NAN; }},
      {"sim.duration", [](Design& d) { d.params[HH_P_DURATION] = -1; }},
      {"sim.duration", [](Design& d) { d.params[HH_P_DURATION] = 1e5; }},
      {"sim.dt", [](Design& d) { d.params[HH_P_DT] = 0; }},
      {"sim.fps", [](Design& d) { d.params[HH_P_FPS] = 0; }},
      {"sim.ground", [](Design& d) { d.params[HH_P_GROUND] = NAN; }},
      {"sim.dt: more than 1e8 steps",
       [](Design& d) { d.params[HH_P_DURATION] = 3600, d.params[HH_P_DT] = 1e-5; }},
      {"body.inertia: principal values",  // a thin rod: no moment about its axis
       [](Design& d) { d.params[HH_P_INERTIA] = 1e-20; }},
      {"force.coefficients", [](Design& d) { d.force[5] = NAN; }},
      {"torque.coefficients", [](Design& d) { d.torque[0] = INFINITY; }},
      {"vertices", [](Design& d) { d.vertices = {0, 0, NAN}; }},
  };
  const auto refused = [](const Design& d, int degree, int mode, int buffer, const char* what) {
    const int max = std::max(1, hh_sim_max_frames(2, 60));
    Vec frames(std::size_t(max) * HH_FRAME_VALUES, 7.0);
    int count = -5, end = -5;
    const int n = int(d.vertices.size() / 3);
    const int status = hh_simulate(d.params.data(), degree, d.force.data(), d.torque.data(),
                                   n ? d.vertices.data() : nullptr, n, mode, frames.data(),
                                   buffer < 0 ? max : buffer, &count, &end);
    CAPTURE(what);
    const std::string message = hh_last_error();
    CAPTURE(message);
    CHECK(status == HH_BAD_ARGUMENT);
    CHECK(std::string(hh_last_error()).find(what) != std::string::npos);
    CHECK(count == -5);
    CHECK(end == -5);
    CHECK(std::all_of(frames.begin(), frames.end(), [](double v) { return v == 7.0; }));
  };
  for (const Case& c : cases) {
    Design d;
    c.change(d);
    refused(d, d.degree, HH_SIM_EXACT, -1, c.message);
  }
  const Design good;
  refused(good, 61, HH_SIM_EXACT, -1, "degree");
  refused(good, -1, HH_SIM_EXACT, -1, "degree");
  refused(good, good.degree, 2, -1, "mode");
  refused(good, good.degree, HH_SIM_FAST, 120, "frames");  // 121 are needed
  CHECK(hh_simulate(nullptr, 2, good.force.data(), good.torque.data(), nullptr, 0, 0, nullptr,
                    0, nullptr, nullptr) == HH_BAD_ARGUMENT);
}
