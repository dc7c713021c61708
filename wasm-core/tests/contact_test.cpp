// Contact and settling (sim.contact "settle", sim/contact.h) through hh_simulate and
// hh_simulate_on_set: a leaf-like plate dropped flat and on its edge comes to rest lying flat,
// no hull point goes below the ground by more than 1 mm at any step, friction stops a slide,
// restitution 0 does not bounce (0.5 does, to e^2 of the height), a table-top set holds the
// bodies dropped over it and not the others; the hull and the BVH on their own.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "bindings/hedgehog_api.h"
#include "sim/contact_hull.h"
#include "sim/quaternion.h"
#include "sim/static_mesh.h"

using namespace hedgehog;

namespace {

using Vec = std::vector<double>;
enum { kT = 0, kP = 1, kQ = 4, kV = 8, kW = 11 };
const double kC1 = std::sqrt(3.0 / (4.0 * M_PI));

// A flat elliptical plate in the body x-z plane (normal: body y), semi-axes a (x) and c (z),
// a centre vertex and `rim` outline vertices, 2 g, the thin plate's inertia.
struct Plate {
  double a = 0.03, c = 0.02, mass = 0.002;
  Vec vertices;
  Plate(int rim = 40) {
    vertices = {0, 0, 0};
    for (int k = 0; k < rim; ++k) {
      const double t = 2 * M_PI * k / rim;
      vertices.insert(vertices.end(), {a * std::cos(t), 0, c * std::sin(t)});
    }
  }
};

struct Setup {
  Vec params = Vec(HH_SIM_DEFAULTS, HH_SIM_DEFAULTS + HH_SIM_PARAMS);
  int degree = 1;
  Vec force = Vec(12, 0.0), torque = Vec(12, 0.0), vertices;
  int set_handle = 0;

  explicit Setup(const Plate& plate) {
    vertices = plate.vertices;
    const double m = plate.mass, a = plate.a, c = plate.c;
    set(HH_P_MASS, {m});
    set(HH_P_INERTIA, {m * c * c / 4, 0, 0, 0, m * (a * a + c * c) / 4, 0, 0, 0, m * a * a / 4});
    set(HH_P_POSITION, {0, 0.5, 0});
    set(HH_P_DURATION, {4});
    set(HH_P_FPS, {1000});  // a frame at every step of 1 ms: the checks see every step
    set(HH_P_CONTACT, {HH_CONTACT_SETTLE});
  }
  void set(int at, std::initializer_list<double> values) {
    std::copy(values.begin(), values.end(), params.begin() + at);
  }
  // c_F(d) = k d: isotropic drag, so that the plate falls through air.
  void drag(double k) { force[3 * 1 + 1] = force[3 * 2 + 2] = force[3 * 3 + 0] = k / kC1; }
};

struct Run {
  Vec frames;
  int count = 0, end = -1;
  const double* frame(int i) const { return frames.data() + std::size_t(i) * HH_FRAME_VALUES; }
  const double* last() const { return frame(count - 1); }
};

Run run(const Setup& s) {
  Run r;
  const int max = hh_sim_max_frames(s.params[HH_P_DURATION], s.params[HH_P_FPS]);
  REQUIRE(max > 0);
  r.frames.assign(std::size_t(max) * HH_FRAME_VALUES, 0.0);
  const int n = int(s.vertices.size() / 3);
  const int status = hh_simulate_on_set(s.params.data(), s.degree, s.force.data(),
                                        s.torque.data(), n ? s.vertices.data() : nullptr, n,
                                        HH_SIM_EXACT, s.set_handle, r.frames.data(), max, &r.count,
                                        &r.end);
  INFO(hh_last_error());
  REQUIRE(status == HH_OK);
  REQUIRE(r.count >= 1);
  return r;
}

Vec3 vec3(const double* p) { return Vec3(p[0], p[1], p[2]); }
Mat3 rotation(const double* f) { return rotation_matrix(Quat(f[kQ], f[kQ + 1], f[kQ + 2], f[kQ + 3])); }

// The lowest height of the body's vertices in a frame.
double lowest(const Vec& vertices, const double* f) {
  const Mat3 r = rotation(f);
  double low = INFINITY;
  for (std::size_t i = 0; i < vertices.size(); i += 3)
    low = std::min(low, f[kP + 1] + (r * Vec3(vertices[i], vertices[i + 1], vertices[i + 2]))[1]);
  return low;
}

// Degrees between the plate's normal (body y) and the world's vertical.
double tilt_deg(const double* f) {
  const double cosine = std::abs(rotation(f).col(1)[1]);
  return std::acos(std::min(1.0, cosine)) * 180 / M_PI;
}

// The time of the first frame whose lowest vertex is within 1 mm of `surface`.
double landing_time(const Run& r, const Vec& vertices, double surface) {
  for (int i = 0; i < r.count; ++i)
    if (lowest(vertices, r.frame(i)) < surface + 1e-3) return r.frame(i)[kT];
  return INFINITY;
}

Quat about_x(double degrees) {
  const double h = degrees * M_PI / 360;
  return Quat(std::sin(h), 0, 0, std::cos(h));
}

// A closed box [lo, hi], outward winding: 8 vertices, 12 triangles.
void box_mesh(const Vec3& lo, const Vec3& hi, Vec& v, std::vector<int>& f) {
  v.clear();
  for (int k = 0; k < 8; ++k)
    v.insert(v.end(), {k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2]});
  f = {0, 2, 1, 1, 2, 3,  4, 5, 6, 5, 7, 6,  0, 1, 4, 1, 5, 4,
       2, 6, 3, 3, 6, 7,  0, 4, 2, 2, 4, 6,  1, 3, 5, 3, 7, 5};
}

}  // namespace

TEST_CASE("contact: a plate dropped flat or on its edge comes to rest lying flat within 2 s") {
  const Plate plate;
  // On its edge: within half a degree of standing (exactly upright it stands in an unstable
  // equilibrium that only rounding breaks: the next case).
  for (double tilt : {0.0, 89.5, 60.0, 120.0}) {
    CAPTURE(tilt);
    Setup s(plate);
    s.drag(0.002);
    const Quat q = about_x(tilt);
    s.set(HH_P_ORIENTATION, {q[0], q[1], q[2], q[3]});
    const Run r = run(s);
    CHECK(r.end == HH_END_REST);
    const double landed = landing_time(r, s.vertices, 0);
    CHECK(r.last()[kT] - landed <= 2.0);
    CHECK(tilt_deg(r.last()) < 3);
    double deepest = 0;
    for (int i = 0; i < r.count; ++i) deepest = std::min(deepest, lowest(s.vertices, r.frame(i)));
    CHECK(deepest > -1e-3);
    // At rest it lies on the ground: its lowest point there, its centre within 1 mm above.
    CHECK(std::abs(lowest(s.vertices, r.last())) < 1e-3);
    CHECK(r.last()[kP + 1] < 1e-3 + 1e-6);
    CHECK(vec3(r.last() + kV).norm() < 0.01);
  }
}

TEST_CASE("contact: a plate dropped exactly upright does not rest standing on its edge") {
  Setup s{Plate()};
  s.set(HH_P_DURATION, {6});
  const Quat q = about_x(90);
  s.set(HH_P_ORIENTATION, {q[0], q[1], q[2], q[3]});
  const Run r = run(s);
  CHECK(r.end == HH_END_REST);  // it falls over in the end (rounding grows e^(20 t))
  CHECK(tilt_deg(r.last()) < 3);
}

TEST_CASE("contact: sim.contact stop is today's rule (the first contact ends the fall)") {
  const Plate plate;
  Setup s(plate);
  s.set(HH_P_CONTACT, {HH_CONTACT_STOP});
  const Run r = run(s);
  CHECK(r.end == HH_END_GROUND);
  CHECK(std::abs(lowest(s.vertices, r.last())) < 1e-9);
}

TEST_CASE("contact: friction stops a slide where Coulomb's law says; without it the plate slides on") {
  const Plate plate;
  const double v0 = 1, g = 9.81;
  for (double mu : {0.5, 0.25, 0.0}) {
    CAPTURE(mu);
    Setup s(plate);
    s.set(HH_P_POSITION, {0, 0, 0});  // lying on the ground
    s.set(HH_P_VELOCITY, {v0, 0, 0});
    s.set(HH_P_FRICTION, {mu});
    s.set(HH_P_DURATION, {1.5});
    const Run r = run(s);
    if (mu > 0) {
      CHECK(r.end == HH_END_REST);
      const double distance = v0 * v0 / (2 * mu * g);  // v0^2 / (2 mu g)
      CHECK(r.last()[kP] == doctest::Approx(distance).epsilon(0.03));
      // Stopped at v0 / (mu g), then still for the rest time.
      CHECK(r.last()[kT] == doctest::Approx(v0 / (mu * g) + 0.5).epsilon(0.05));
    } else {
      CHECK(r.end == HH_END_DURATION);
      CHECK(r.last()[kP] == doctest::Approx(v0 * 1.5).epsilon(1e-3));
    }
    for (int i = 0; i < r.count; ++i) CHECK(lowest(s.vertices, r.frame(i)) > -1e-3);
  }
}

TEST_CASE("contact: restitution 0 does not bounce; 0.5 bounces to e^2 of the drop") {
  Plate plate;
  Vec cube;
  std::vector<int> faces;
  box_mesh(Vec3(-0.02, -0.02, -0.02), Vec3(0.02, 0.02, 0.02), cube, faces);
  for (double e : {0.0, 0.5}) {
    CAPTURE(e);
    Setup s(plate);
    s.vertices = cube;
    s.set(HH_P_MASS, {0.01});
    const double i = 0.01 * (0.04 * 0.04) / 6;
    s.set(HH_P_INERTIA, {i, 0, 0, 0, i, 0, 0, 0, i});
    s.set(HH_P_POSITION, {0, 0.52, 0});  // its bottom face 0.5 m up
    s.set(HH_P_RESTITUTION, {e});
    const Run r = run(s);
    const double landed = landing_time(r, s.vertices, 0);
    double after = 0;  // the highest its bottom gets after the first landing
    for (int k = 0; k < r.count; ++k)
      if (r.frame(k)[kT] > landed + 0.01) after = std::max(after, lowest(s.vertices, r.frame(k)));
    if (e == 0)
      CHECK(after < 1e-3);
    else
      CHECK(after == doctest::Approx(e * e * 0.5).epsilon(0.05));
    CHECK(r.end == HH_END_REST);
  }
}

TEST_CASE("contact: a table-top set holds the plates dropped over it; the others land on the ground") {
  Vec v;
  std::vector<int> f;
  const double top = 0.75;
  box_mesh(Vec3(-0.5, top - 0.03, -0.5), Vec3(0.5, top, 0.5), v, f);
  const int table = hh_set_create(v.data(), int(v.size() / 3), f.data(), int(f.size() / 3));
  REQUIRE(table > 0);
  const Plate plate;
  struct Drop { double x, z, tilt, rests_on; };
  for (const Drop& d : {Drop{0, 0, 0, top}, Drop{0.3, -0.2, 90, top}, Drop{0.2, 0.1, 40, top},
                        Drop{1.2, 0, 0, 0}, Drop{-0.9, 0.7, 70, 0}}) {
    CAPTURE(d.x);
    CAPTURE(d.tilt);
    Setup s(plate);
    s.set_handle = table;
    s.drag(0.002);
    s.set(HH_P_POSITION, {d.x, 1.5, d.z});
    const Quat q = about_x(d.tilt);
    s.set(HH_P_ORIENTATION, {q[0], q[1], q[2], q[3]});
    const Run r = run(s);
    CHECK(r.end == HH_END_REST);
    CHECK(lowest(s.vertices, r.last()) == doctest::Approx(d.rests_on).epsilon(1e-3));
    CHECK(tilt_deg(r.last()) < 3);
    // No point ever under the table's top (over it) or the ground by more than 1 mm.
    const double floor = d.rests_on;
    for (int i = 0; i < r.count; ++i) CHECK(lowest(s.vertices, r.frame(i)) > floor - 1e-3);
  }
  hh_set_destroy(table);
}

TEST_CASE("contact: a plate with its centre past the table's edge tips off it and rests on the ground") {
  Vec v;
  std::vector<int> f;
  box_mesh(Vec3(-0.5, 0.72, -0.5), Vec3(0.5, 0.75, 0.5), v, f);
  const int table = hh_set_create(v.data(), int(v.size() / 3), f.data(), int(f.size() / 3));
  REQUIRE(table > 0);
  Setup s{Plate()};
  s.set_handle = table;
  s.set(HH_P_POSITION, {0.51, 1.0, 0});  // its centre 1 cm past the edge x = 0.5, 2 cm over
  const Run r = run(s);
  CHECK(r.end == HH_END_REST);
  CHECK(std::abs(lowest(s.vertices, r.last())) < 1e-3);
  hh_set_destroy(table);
}

TEST_CASE("contact: bad sets are refused with a message; an unknown handle too") {
  Vec v = {0, 0, 0, 1, 0, 0, 0, 0, 1};
  std::vector<int> f = {0, 1, 5};
  CHECK(hh_set_create(v.data(), 3, f.data(), 1) == 0);
  CHECK(std::string(hh_last_error()).find("names vertex 5") != std::string::npos);
  v[4] = NAN;
  f = {0, 1, 2};
  CHECK(hh_set_create(v.data(), 3, f.data(), 1) == 0);
  CHECK(std::string(hh_last_error()).find("finite") != std::string::npos);
  CHECK(hh_set_create(v.data(), 0, f.data(), 0) == 0);
  Setup s{Plate()};
  s.set_handle = 12345;
  Vec frames(HH_FRAME_VALUES * 5000);
  int count = 0, end = 0;
  CHECK(hh_simulate_on_set(s.params.data(), 1, s.force.data(), s.torque.data(), nullptr, 0,
                           HH_SIM_EXACT, s.set_handle, frames.data(), 5000, &count, &end) ==
        HH_BAD_ARGUMENT);
}

TEST_CASE("contact hull: at most 48 support points of the convex hull, spread by farthest points") {
  // A box's 8 corners among 1000 interior points: exactly the corners.
  Vec v;
  std::vector<int> f;
  box_mesh(Vec3(-1, -2, -3), Vec3(1, 2, 3), v, f);
  for (int k = 0; k < 1000; ++k)
    v.insert(v.end(), {std::sin(k) * 0.9, std::cos(3 * k) * 1.9, std::sin(7 * k) * 2.9});
  const ContactHull box = build_contact_hull(v.data(), int(v.size() / 3));
  CHECK(box.points.size() == 8);
  for (const Vec3& p : box.points) CHECK((p.cwiseAbs() - Vec3(1, 2, 3)).norm() < 1e-12);
  // A flat plate's rim of 400 points: 48 of them, every rim point within a 48th of the rim
  // (and a bit) of one taken.
  const Plate plate(400);
  const ContactHull rim = build_contact_hull(plate.vertices.data(), 401);
  CHECK(rim.points.size() == 48);
  double farthest = 0;
  for (std::size_t i = 3; i < plate.vertices.size(); i += 3) {
    const Vec3 p(plate.vertices[i], plate.vertices[i + 1], plate.vertices[i + 2]);
    double nearest = INFINITY;
    for (const Vec3& q : rim.points) nearest = std::min(nearest, (p - q).norm());
    farthest = std::max(farthest, nearest);
  }
  CHECK(farthest < 2 * M_PI * 0.03 / 48);
  // No vertices: the centre of mass.
  const ContactHull none = build_contact_hull(nullptr, 0);
  REQUIRE(none.points.size() == 1);
  CHECK(none.points[0].norm() == 0);
}

TEST_CASE("set BVH: the triangles near a box are those a brute-force search finds") {
  // A 60 x 60 grid of a wavy terrain: 7200 triangles.
  Vec v;
  std::vector<int> f;
  const int n = 60;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) v.insert(v.end(), {i * 0.1, 0.2 * std::sin(i * 0.3 + j * 0.2), j * 0.1});
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
      f.insert(f.end(), {a, b, c, b, d, c});
    }
  const StaticMesh mesh(v.data(), int(v.size() / 3), f.data(), int(f.size() / 3));
  REQUIRE(mesh.ok());
  CHECK(mesh.triangle_count() == 2 * n * n);
  for (int k = 0; k < 50; ++k) {
    Box q;
    const Vec3 c(3 + 2.5 * std::sin(k), 0.1 * std::cos(k), 3 + 2.5 * std::cos(2 * k));
    q.add(c - Vec3::Constant(0.05 + 0.01 * k));
    q.add(c + Vec3::Constant(0.05 + 0.01 * k));
    std::vector<int> found, expected;
    mesh.for_each_near(q, [&](int t) { found.push_back(t); });
    for (int t = 0; t < mesh.triangle_count(); ++t) {
      Box b;
      b.add(mesh.triangle(t).a);
      b.add(mesh.triangle(t).b);
      b.add(mesh.triangle(t).c);
      if (b.meets(q)) expected.push_back(t);
    }
    std::sort(found.begin(), found.end());
    CHECK(found == expected);
  }
}

TEST_CASE("contact: plates spinning down around the table's edge all come to rest lying flat") {
  Vec v;
  std::vector<int> f;
  const double top = 0.75;
  box_mesh(Vec3(-0.5, top - 0.03, -0.5), Vec3(0.5, top, 0.5), v, f);
  const int table = hh_set_create(v.data(), int(v.size() / 3), f.data(), int(f.size() / 3));
  REQUIRE(table > 0);
  const Plate plate;
  int on_table = 0, on_ground = 0;
  for (int k = 0; k < 40; ++k) {
    CAPTURE(k);
    Setup s(plate);
    s.set_handle = table;
    s.drag(0.002);
    s.set(HH_P_DURATION, {8});
    s.set(HH_P_FPS, {100});
    // Within 6 cm of the edge x = 0.5, tilted and spinning (deterministic spread).
    s.set(HH_P_POSITION, {0.5 + 0.06 * std::sin(1.7 * k), 1.2, 0.3 * std::cos(2.3 * k)});
    const Quat q = about_x(170 * std::abs(std::sin(0.9 * k)));
    s.set(HH_P_ORIENTATION, {q[0], q[1], q[2], q[3]});
    s.set(HH_P_ANGULAR_VELOCITY, {6 * std::sin(k), 4 * std::cos(3 * k), 8 * std::sin(5 * k)});
    const Run r = run(s);
    CHECK(r.end == HH_END_REST);
    CHECK(tilt_deg(r.last()) < 3);
    const double rest = lowest(s.vertices, r.last());
    const bool table_top = std::abs(rest - top) < 1e-3;
    CHECK((table_top || std::abs(rest) < 1e-3));
    (table_top ? on_table : on_ground)++;
  }
  CHECK(on_table > 5);
  CHECK(on_ground > 5);
  hh_set_destroy(table);
}
