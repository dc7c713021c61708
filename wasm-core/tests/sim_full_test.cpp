// The simulation beyond OmniAD (added mass, rotational lift, gusts) through hh_simulate:
// the full-model vector, the fast path against a fine exact run with every term on, the
// all-zero terms against today's model, closed forms of Kirchhoff's equations, the topspin
// sign, the divergence note, and the validation of the 64-value block by its layout.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bindings/hedgehog_api.h"
#include "sim/coefficient_fields.h"
#include "sim/gust.h"
#include "sim/quaternion.h"
#include "test_meshes.h"
#include "vector_reader.h"

using namespace hedgehog;
using hedgehog_test::json_numbers;

namespace {
using Vec = std::vector<double>;
enum { kT = 0, kP = 1, kQ = 4, kV = 8, kW = 11, kD = 14, kF = 17, kTau = 20 };

struct Input {
  Vec params = Vec(HH_SIM_DEFAULTS, HH_SIM_DEFAULTS + HH_SIM_PARAMS);
  int degree = 0;
  Vec force = Vec(3, 0.0), torque = Vec(3, 0.0), vertices;
  void set(int at, const Vec& values) { std::copy(values.begin(), values.end(), params.begin() + at); }
};

struct Run {
  Vec frames;
  int count = 0, end = -1;
  std::string note;
  const double* frame(int i) const { return frames.data() + std::size_t(i) * HH_FRAME_VALUES; }
};

Run simulate(const Input& in, int mode = HH_SIM_EXACT) {
  Run r;
  const int max = hh_sim_max_frames(in.params[HH_P_DURATION], in.params[HH_P_FPS]);
  REQUIRE(max > 0);
  r.frames.assign(std::size_t(max) * HH_FRAME_VALUES, 0.0);
  const int n = int(in.vertices.size() / 3);
  const int status = hh_simulate(in.params.data(), in.degree, in.force.data(), in.torque.data(),
                                 n ? in.vertices.data() : nullptr, n, mode, r.frames.data(), max,
                                 &r.count, &r.end);
  const std::string error = hh_last_error();
  CAPTURE(error);
  REQUIRE(status == HH_OK);
  r.note = hh_last_run_note();
  return r;
}

Vec3 vec3(const double* p) { return Vec3(p[0], p[1], p[2]); }
Quat quat(const double* p) { return Quat(p[0], p[1], p[2], p[3]); }

// The design of vectors/full_model_fall.json as a parameter block and fields.
Input full_model_design(const std::string& text) {
  Input in;
  in.degree = int(json_numbers(text, "degree")[0]);
  const struct {
    const char* key;
    int at;
  } keys[] = {{"mass", HH_P_MASS},
              {"inertia", HH_P_INERTIA},
              {"density", HH_P_DENSITY},
              {"wind", HH_P_WIND},
              {"rotationalDrag", HH_P_ROTATIONAL_DRAG},
              {"gravity", HH_P_GRAVITY},
              {"position", HH_P_POSITION},
              {"orientation", HH_P_ORIENTATION},
              {"velocity", HH_P_VELOCITY},
              {"angularVelocity", HH_P_ANGULAR_VELOCITY},
              {"duration", HH_P_DURATION},
              {"dt", HH_P_DT},
              {"fps", HH_P_FPS},
              {"ground", HH_P_GROUND},
              {"translational", HH_P_ADDED_MASS},
              {"rotational", HH_P_ADDED_INERTIA},
              {"rotationalLift", HH_P_ROTATIONAL_LIFT},
              {"seed", HH_P_GUST_SEED},
              {"intensity", HH_P_GUST_INTENSITY},
              {"band", HH_P_GUST_BAND},
              {"start", HH_P_START}};
  for (const auto& k : keys) in.set(k.at, json_numbers(text, k.key));
  in.force = json_numbers(text, "coefficients", 0);
  in.torque = json_numbers(text, "coefficients", 1);
  REQUIRE(in.force.size() == 3 * std::size_t(in.degree + 1) * (in.degree + 1));
  REQUIRE(in.torque.size() == in.force.size());
  return in;
}

// The shipped leaf mesh centred on its centre of mass (0.15 kg/m^2), for ground contact.
Vec leaf_vertices() {
  hedgehog_test::Mesh m;
  REQUIRE(hedgehog_test::read_obj(std::string(HEDGEHOG_PUBLIC_DIR) + "/meshes/leaf.obj", m));
  double mass, com[3], inertia[9];
  REQUIRE(hh_mass_properties(m.v.data(), m.nv(), m.f.data(), m.nf(), 1, 0.15, &mass, com,
                             inertia) == HH_OK);
  m.shift(Vec3(com[0], com[1], com[2]));
  return m.v;
}

std::string full_model_text() {
  return hedgehog_test::read_text(std::string(HEDGEHOG_VECTORS_DIR) + "/full_model_fall.json");
}

// Largest differences in position and orientation between two runs' common frames.
void compare(const Run& a, const Run& b, double& position, double& orientation) {
  position = orientation = 0;
  REQUIRE(a.count == b.count);
  for (int i = 0; i < a.count; ++i) {
    position = std::max(position, (vec3(a.frame(i) + kP) - vec3(b.frame(i) + kP)).norm());
    orientation = std::max(orientation,
                           quat_distance(quat(a.frame(i) + kQ), quat(b.frame(i) + kQ)));
  }
}
}  // namespace

TEST_CASE("sim full: vectors/full_model_fall.json (DOP853) is reproduced by RK4") {
  // The vector's states every 0.1 s over 1.5 s of a fast tumble; frames every 0.1 s with
  // exact steps: fps 10 gives n = 100 steps of 1 ms (or 1000 of 0.1 ms).
  // Measured: RK4's error converges as h^4 onto the vector (0.5 s: 5.7e-8 m at 1 ms, 4.4e-9 m
  // at 0.5 ms; at 0.1 ms 8e-8 m over all 1.5 s, the vector's own accuracy), but the tumble
  // amplifies the 1 ms step's error past 1e-6 m by 0.8 s (1.2e-6 m; 2.3e-6 m at 1 s, 4.5e-5 m at
  // 1.5 s). So 1 ms is held to 1e-6 m up to 0.7 s, and 0.1 ms to 1e-6 m over the whole vector.
  const std::string text = full_model_text();
  Input in = full_model_design(text);
  const Vec states = json_numbers(text, "states");
  const int rows = int(states.size() / 8);
  REQUIRE(rows == 16);
  in.set(HH_P_FPS, {10});
  in.set(HH_P_DURATION, {states[8 * (rows - 1)]});
  // The design's mesh is the leaf: its vertices for ground contact, which never comes (the
  // body stays above 2 m, the leaf's radius is 3 cm).
  in.vertices = leaf_vertices();
  for (const double dt : {1e-3, 1e-4}) {
    in.set(HH_P_DT, {dt});
    const Run r = simulate(in, HH_SIM_EXACT);
    REQUIRE(r.end == HH_END_DURATION);
    REQUIRE(r.count == rows);
    const double until = dt == 1e-3 ? 0.7 + 1e-9 : INFINITY;
    double worst_p = 0, worst_q = 0, lowest = INFINITY;
    for (int i = 0; i < rows; ++i) {
      const double* s = &states[8 * i];
      const double* f = r.frame(i);
      CHECK(f[kT] == doctest::Approx(s[0]).epsilon(1e-12));
      lowest = std::min(lowest, f[kP + 1]);
      if (s[0] > until) continue;
      worst_p = std::max(worst_p, (vec3(f + kP) - Vec3(s[1], s[2], s[3])).norm());
      worst_q = std::max(worst_q, quat_distance(quat(f + kQ), Quat(s[4], s[5], s[6], s[7])));
    }
    MESSAGE("full model vs DOP853, h = " << dt << " s, up to t = " << std::min(until, 1.5)
                                         << " s: position " << worst_p << " m, orientation "
                                         << worst_q);
    CHECK(worst_p < 1e-6);
    CHECK(worst_q < 1e-5);
    CHECK(lowest > 2);
    if (dt == 1e-3) {
      // The same without the mesh (contact by the centre of mass): the same frames.
      Input com = in;
      com.vertices.clear();
      CHECK(simulate(com, HH_SIM_EXACT).frames == r.frames);
    }
  }
}

TEST_CASE("sim full: the fast path matches a 1e-5 s exact run within 1 mm and 0.001 over the "
          "first second with every term on") {
  Input in = full_model_design(full_model_text());
  in.set(HH_P_DURATION, {1});
  in.set(HH_P_ANGULAR_VELOCITY, {3, -5, 2});
  const Run fast = simulate(in, HH_SIM_FAST);
  in.set(HH_P_DT, {1e-5});
  const Run exact = simulate(in, HH_SIM_EXACT);
  REQUIRE(fast.end == HH_END_DURATION);
  REQUIRE(exact.end == HH_END_DURATION);
  double position, orientation;
  compare(fast, exact, position, orientation);
  MESSAGE("fast vs exact, all terms, over 1 s: position " << position << " m, orientation "
                                                          << orientation);
  CHECK(position < 1e-3);
  CHECK(orientation < 1e-3);
  // Every term mattered: without them the fall is elsewhere by far more than the tolerance.
  Input plain = in;
  plain.set(HH_P_ADDED_MASS, Vec(9, 0.0));
  plain.set(HH_P_ADDED_INERTIA, Vec(9, 0.0));
  plain.set(HH_P_ROTATIONAL_LIFT, Vec(3, 0.0));
  plain.set(HH_P_GUST_INTENSITY, Vec(2, 0.0));
  const Run without = simulate(plain, HH_SIM_EXACT);
  double p2, q2;
  compare(without, exact, p2, q2);
  CHECK(p2 > 100 * 1e-3);
}

TEST_CASE("sim full: all-zero new terms are today's model, step for step") {
  // Today's model written out here (model.md "Rigid-body motion", RK4 at the same h) with
  // the exact fields, against hh_simulate with zero added mass, lift and gust intensity but
  // a gust seed, band and start that must then have no effect.
  Input in = full_model_design(full_model_text());
  in.set(HH_P_ADDED_MASS, Vec(9, 0.0));
  in.set(HH_P_ADDED_INERTIA, Vec(9, 0.0));
  in.set(HH_P_ROTATIONAL_LIFT, Vec(3, 0.0));
  in.set(HH_P_GUST_INTENSITY, Vec(2, 0.0));
  in.set(HH_P_DURATION, {0.5});
  in.set(HH_P_ANGULAR_VELOCITY, {2, 1, -3});
  const Run r = simulate(in, HH_SIM_EXACT);
  REQUIRE(r.end == HH_END_DURATION);

  const double* p = in.params.data();
  const double m = p[HH_P_MASS], rho = p[HH_P_DENSITY];
  const Mat3 inertia = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(p + HH_P_INERTIA);
  const Mat3 inertia_inv = inertia.inverse();
  const Vec3 wind = vec3(p + HH_P_WIND), c_rot = vec3(p + HH_P_ROTATIONAL_DRAG),
             g = vec3(p + HH_P_GRAVITY);
  ExactFields fields(in.degree, in.force.data(), in.torque.data());
  using S = Eigen::Matrix<double, 13, 1>;  // x, v, q, omega
  const auto rate = [&](const S& y) {
    const Quat q = y.segment<4>(6);
    const Vec3 v = y.segment<3>(3), w = y.segment<3>(10);
    const Mat3 rot = rotation_matrix(q);
    const Vec3 ub = rot.transpose() * (wind - v);
    const double s = ub.norm();
    double c[6];
    fields.eval(ub / s, c);
    const double dyn = 0.5 * rho * s * s;
    const Vec3 torque = dyn * Vec3(c[3], c[4], c[5]) - 0.5 * rho * w.norm() * c_rot.cwiseProduct(w);
    S dy;
    dy.segment<3>(0) = v;
    dy.segment<3>(3) = g + rot * (dyn * Vec3(c[0], c[1], c[2])) / m;
    dy.segment<4>(6) = quat_rate(q, w);
    dy.segment<3>(10) = inertia_inv * (torque - w.cross(inertia * w));
    return dy;
  };
  S y;
  y << vec3(p + HH_P_POSITION), vec3(p + HH_P_VELOCITY), quat(p + HH_P_ORIENTATION),
      vec3(p + HH_P_ANGULAR_VELOCITY);
  const int n = int(std::ceil((1.0 / p[HH_P_FPS]) / p[HH_P_DT] - 1e-9));
  const double h = (1.0 / p[HH_P_FPS]) / n;
  double worst = 0;
  for (int k = 0; k < r.count; ++k) {
    const double* f = r.frame(k);
    Eigen::Matrix<double, 13, 1> got;
    got << vec3(f + kP), vec3(f + kV), quat(f + kQ), vec3(f + kW);
    worst = std::max(worst, (got - y).cwiseAbs().maxCoeff() / std::max(1.0, y.cwiseAbs().maxCoeff()));
    for (int s = 0; s < n; ++s) {
      const S k1 = rate(y), k2 = rate(y + 0.5 * h * k1), k3 = rate(y + 0.5 * h * k2),
              k4 = rate(y + h * k3);
      y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      y.segment<4>(6) /= y.segment<4>(6).norm();
    }
  }
  MESSAGE("zero new terms vs the OmniAD model written out: " << worst);
  CHECK(worst < 1e-12);
  // And the gust's seed, band and start are inert without intensity.
  Input defaults = in;
  defaults.set(HH_P_GUST_SEED, {0});
  defaults.set(HH_P_GUST_BAND, {0.05, 2});
  defaults.set(HH_P_START, {0});
  CHECK(simulate(defaults, HH_SIM_EXACT).frames == r.frames);
}

TEST_CASE("sim full: Kirchhoff's equations conserve energy and impulse; Munk's moment turns") {
  // No air loads (density 0), no gravity: a body with anisotropic A and B coasting and
  // tumbling. Conserved: E = 1/2 V.(m + A)V + 1/2 w.(I + B)w and the world impulse
  // R (m 1 + A) V, with V = R^T v (no wind).
  Input in;
  in.set(HH_P_MASS, {0.002});
  in.set(HH_P_INERTIA, {3e-7, 0, 0, 0, 9e-7, 0, 0, 0, 6e-7});
  in.set(HH_P_DENSITY, {0});
  in.set(HH_P_GRAVITY, {0, 0, 0});
  in.set(HH_P_ADDED_MASS, {1e-4, 2e-5, 0, 2e-5, 3e-3, 0, 0, 0, 2e-4});
  in.set(HH_P_ADDED_INERTIA, {4e-7, 0, 0, 0, 1e-8, 0, 0, 0, 7e-7});
  in.set(HH_P_POSITION, {0, 100, 0});
  in.set(HH_P_VELOCITY, {0.6, -0.8, 0.1});
  in.set(HH_P_ANGULAR_VELOCITY, {0.5, 1, -0.3});
  in.set(HH_P_DURATION, {3});
  // RK4's drift goes as h^4 (measured 8e-8 at 1 ms, 4e-9 at 0.5 ms, 2.4e-10 at 0.25 ms).
  in.set(HH_P_DT, {2.5e-4});
  const Run r = simulate(in);
  REQUIRE(r.end == HH_END_DURATION);
  const Mat3 a = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
      in.params.data() + HH_P_ADDED_MASS);
  const Mat3 mass = 0.002 * Mat3::Identity() + a;
  const Mat3 j = Vec3(3e-7 + 4e-7, 9e-7 + 1e-8, 6e-7 + 7e-7).asDiagonal();
  const auto energy_impulse = [&](const double* f, double& e, Vec3& impulse) {
    const Mat3 rot = rotation_matrix(quat(f + kQ));
    const Vec3 vb = rot.transpose() * vec3(f + kV), w = vec3(f + kW);
    e = 0.5 * vb.dot(mass * vb) + 0.5 * w.dot(j * w);
    impulse = rot * (mass * vb);
  };
  double e0, e1;
  Vec3 p0, p1;
  energy_impulse(r.frame(0), e0, p0);
  double worst_e = 0, worst_p = 0, turned = 0;
  for (int i = 1; i < r.count; ++i) {
    energy_impulse(r.frame(i), e1, p1);
    worst_e = std::max(worst_e, std::abs(e1 - e0) / e0);
    worst_p = std::max(worst_p, (p1 - p0).norm() / p0.norm());
    turned = std::max(turned, quat_distance(quat(r.frame(i) + kQ), quat_identity()));
  }
  MESSAGE("Kirchhoff drift over 3 s: energy " << worst_e << ", impulse " << worst_p);
  CHECK(worst_e < 1e-9);
  CHECK(worst_p < 1e-9);
  CHECK(turned > 0.1);
  // Without Munk's moment (sign flipped or left out) the energy would not be conserved: the
  // check above sees it, and the velocity does change direction in the world (the body is
  // not a point mass).
  CHECK((vec3(r.frame(r.count - 1) + kV).normalized() - Vec3(0.6, -0.8, 0.1).normalized()).norm() > 1e-3);
}

TEST_CASE("sim full: added mass slows free fall to m g / (m + a); a gust drags a body along") {
  Input in;
  const double m = 0.002, a = 0.003;
  in.set(HH_P_MASS, {m});
  in.set(HH_P_DENSITY, {0});
  in.set(HH_P_POSITION, {0, 100, 0});
  in.set(HH_P_ADDED_MASS, {a, 0, 0, 0, a, 0, 0, 0, a});
  in.set(HH_P_DURATION, {2});
  const Run fall = simulate(in);
  const double t = fall.frame(fall.count - 1)[kT];
  CHECK(fall.frame(fall.count - 1)[kP + 1] ==
        doctest::Approx(100 - 0.5 * 9.81 * m / (m + a) * t * t).epsilon(1e-12));

  // Zero gravity, no mean wind, gusts: (m + a) dv/dt = a dw/dt, so v(t) = a/(m + a) (w(t) - w(0)).
  in.set(HH_P_GRAVITY, {0, 0, 0});
  in.set(HH_P_GUST_SEED, {9});
  in.set(HH_P_GUST_INTENSITY, {1.5, 0.5});
  in.set(HH_P_START, {3});
  const Run gusty = simulate(in);
  GustParams g;
  g.seed = 9;
  g.sigma_h = 1.5;
  g.sigma_v = 0.5;
  g.start = 3;
  const GustField field(Vec3::Zero(), g);
  const Vec3 w0 = field.at(0, Vec3::Zero(), Vec3::Zero()).wind;
  double worst = 0, largest = 0;
  for (int i = 0; i < gusty.count; ++i) {
    const double* f = gusty.frame(i);
    const Vec3 want = a / (m + a) * (field.at(f[kT], Vec3::Zero(), Vec3::Zero()).wind - w0);
    worst = std::max(worst, (vec3(f + kV) - want).norm());
    largest = std::max(largest, want.norm());
  }
  CHECK(largest > 0.1);
  CHECK(worst < 1e-9 * largest);
}

TEST_CASE("sim full: topspin (omega = -z) on a body moving along +x pushes it down (-y)") {
  Input in;
  const double c = 2e-4, rho = 1.225;
  in.set(HH_P_MASS, {0.01});
  in.set(HH_P_GRAVITY, {0, 0, 0});
  in.set(HH_P_VELOCITY, {1, 0, 0});
  in.set(HH_P_ANGULAR_VELOCITY, {0, 0, -1});
  in.set(HH_P_ROTATIONAL_LIFT, {0, 0, c});
  in.set(HH_P_DURATION, {0.5});
  const Run r = simulate(in);
  // f_R = 1/2 rho (c_R o omega) x V = 1/2 rho (0, 0, -c) x (1, 0, 0) = (0, -1/2 rho c, 0).
  const Vec3 f0 = vec3(r.frame(0) + kF);
  CHECK((f0 - Vec3(0, -0.5 * rho * c, 0)).norm() < 1e-18);
  CHECK(r.frame(r.count - 1)[kP + 1] < 2 - 1e-3);  // it curved down from y = 2
  // Backspin lifts.
  in.set(HH_P_ANGULAR_VELOCITY, {0, 0, 1});
  CHECK(simulate(in).frame(0)[kF + 1] == doctest::Approx(0.5 * rho * c));
}

TEST_CASE("sim full: a diverged run says why and when; a normal run has no note") {
  Input in;
  in.degree = 0;
  in.force = {0, 1e12, 0};  // c_F = (0, 1e12 Y_00, 0): far too strong
  in.set(HH_P_POSITION, {0, 100, 0});
  in.set(HH_P_VELOCITY, {0, -1, 0});
  const Run r = simulate(in);
  REQUIRE(r.end == HH_END_DIVERGED);
  CAPTURE(r.note);
  CHECK(r.note.rfind("diverged at t = ", 0) == 0);
  CHECK(r.note.find("above 1e3 m/s") != std::string::npos);
  in.force = {0, 0, 0};
  CHECK(simulate(in).note.empty());
}

TEST_CASE("sim full: the block is validated by its layout; messages name the key and range") {
  struct Case {
    const char* key;
    int at;
    Vec values;
    const char* message;  // the whole message where given, else the key path must lead it
  };
  const Case cases[] = {
      {"body.mass", HH_P_MASS, {1e-300},
       "body.mass: 1e-300 is out of range, must be in [1e-07, 1000] kg"},
      {"air.density", HH_P_DENSITY, {1e6},
       "air.density: 1000000 is out of range, must be in [0, 1500] kg/m^3"},
      {"body.addedMass.translational", HH_P_ADDED_MASS, {1e-4, 0, 0, 0, -1e-4, 0, 0, 0, 1e-4},
       nullptr},
      {"body.addedMass.rotational", HH_P_ADDED_INERTIA, {1e-8, 1e-9, 0, 0, 1e-8, 0, 0, 0, 1e-8},
       nullptr},
      {"air.rotationalLift", HH_P_ROTATIONAL_LIFT, {0, -1e-4, 0},
       "air.rotationalLift: [0, -0.0001, 0] is out of range, must be in [0, 1000] m^3"},
      {"air.gust.band", HH_P_GUST_BAND, {2, 1},
       "air.gust.band: [2, 1] is not a band, must be 0 < low < high <= 50 Hz"},
      {"air.gust.seed", HH_P_GUST_SEED, {4294967296.0},
       "air.gust.seed: 4294967296 is not allowed, must be an integer in [0, 4294967295]"},
      {"air.gust.seed", HH_P_GUST_SEED, {1.5}, nullptr},
      {"air.gust.intensity", HH_P_GUST_INTENSITY, {NAN, 0}, nullptr},
      {"sim.start", HH_P_START, {-1}, nullptr},
      {"initial.orientation", HH_P_ORIENTATION, {0, 0, 0, 2}, nullptr},
      {"air.wind", HH_P_WIND, {200, 0, 0}, nullptr},
  };
  const auto refused = [](const Input& in, const std::string& want, bool exact) {
    Vec frames(std::size_t(hh_sim_max_frames(10, 60)) * HH_FRAME_VALUES, 7.0);
    int count = -5, end = -5;
    const int status = hh_simulate(in.params.data(), in.degree, in.force.data(),
                                   in.torque.data(), nullptr, 0, HH_SIM_FAST, frames.data(),
                                   hh_sim_max_frames(10, 60), &count, &end);
    const std::string message = hh_last_error();
    CAPTURE(message);
    CHECK(status == HH_BAD_ARGUMENT);
    if (exact)
      CHECK(message == want);
    else
      CHECK(message.rfind(want + ": ", 0) == 0);
    CHECK(count == -5);
    CHECK(std::all_of(frames.begin(), frames.end(), [](double v) { return v == 7.0; }));
  };
  for (const Case& c : cases) {
    Input in;
    in.set(c.at, c.values);
    refused(in, c.message ? c.message : c.key, c.message != nullptr);
  }
  // Every field refuses NaN with its own key path.
  for (const hh_param_field& f : HH_SIM_FIELDS) {
    for (int i = 0; i < f.length; ++i) {
      Input in;
      in.params[f.offset + i] = NAN;
      refused(in, f.key, false);
    }
  }
  // The cross-field rule: frames x steps per frame <= 1e8.
  Input in;
  in.set(HH_P_DURATION, {3600});
  in.set(HH_P_DT, {1e-6});
  Vec frames(std::size_t(hh_sim_max_frames(3600, 60)) * HH_FRAME_VALUES);
  int count, end;
  CHECK(hh_simulate(in.params.data(), 0, in.force.data(), in.torque.data(), nullptr, 0,
                    HH_SIM_FAST, frames.data(), hh_sim_max_frames(3600, 60), &count,
                    &end) == HH_BAD_ARGUMENT);
  CHECK(std::string(hh_last_error()).rfind("sim.dt: more than 1e8 steps", 0) == 0);
  // The defaults of the layout are valid, and a positive semi-definite A with a zero
  // principal value (a flat plate's) is allowed.
  Input good;
  good.set(HH_P_ADDED_MASS, {0, 0, 0, 0, 5e-5, 0, 0, 0, 0});
  CHECK(simulate(good).end == HH_END_GROUND);
}
