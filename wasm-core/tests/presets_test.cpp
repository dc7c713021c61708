// Presets from geometry: exact mass properties, the per-face quasi-steady model, the chord
// table, validation, and the shipped meshes (public/meshes).
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "bindings/hedgehog_api.h"
#include "presets/extent.h"
#include "presets/face_model.h"
#include "presets/mass_properties.h"
#include "sh/samples.h"
#include "test_meshes.h"

using namespace hedgehog;
using hedgehog_test::Mesh;
using hedgehog_test::read_obj;

namespace {

// Axis-aligned box [lo, hi], 12 outward-wound triangles.
Mesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.add(Eigen::Vector3d(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                          i & 4 ? hi.z() : lo.z()));
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    m.tri(q[0], q[1], q[2]);
    m.tri(q[0], q[2], q[3]);
  }
  return m;
}

// Icosphere of radius r (vertices on the sphere), outward winding, 20 * 4^level triangles.
Mesh icosphere(double r, int level) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> pts = {{-1, p, 0}, {1, p, 0},  {-1, -p, 0}, {1, -p, 0},
                                      {0, -1, p}, {0, 1, p},  {0, -1, -p}, {0, 1, -p},
                                      {p, 0, -1}, {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  for (auto& q : pts) q.normalize();
  std::vector<std::array<int, 3>> faces = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      pts.push_back((pts[a] + pts[b]).normalized());
      return mid[key] = int(pts.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& t : faces) {
      const int a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      next.push_back({t[0], a, c});
      next.push_back({t[1], b, a});
      next.push_back({t[2], c, b});
      next.push_back({a, b, c});
    }
    faces = next;
  }
  Mesh m;
  for (const auto& q : pts) m.add(r * q);
  for (const auto& t : faces) m.tri(t[0], t[1], t[2]);
  return m;
}

// Flat w x h plate in the xz plane (normal +y) centred on the origin, n x n quads.
Mesh plate(double w, double h, int n) {
  Mesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      m.add(Eigen::Vector3d(w * (double(i) / n - 0.5), 0, h * (double(j) / n - 0.5)));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + n + 1;
      m.tri(a, a + 1, b + 1);
      m.tri(a, b + 1, b);
    }
  return m;
}

MassProperties props(const Mesh& m, bool thin, double density) {
  MassProperties p;
  const std::string error = mass_properties(m.view(), thin, density, p);
  REQUIRE_MESSAGE(error.empty(), error);
  return p;
}

std::unique_ptr<FaceModel> model(const Mesh& m, bool closed) {
  std::unique_ptr<FaceModel> fm;
  const std::string error = FaceModel::build(m.view(), closed, fm);
  REQUIRE_MESSAGE(error.empty(), error);
  return fm;
}

double max_abs(const Eigen::Matrix3d& a) { return a.cwiseAbs().maxCoeff(); }

}  // namespace

// --- mass properties ------------------------------------------------------------------------

TEST_CASE("unit cube: mass, centre and inertia are exact, wherever it sits") {
  const double rho = 700;
  const Mesh cube = box({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5});
  MassProperties p = props(cube, false, rho);
  CHECK(p.mass == doctest::Approx(rho).epsilon(1e-14));
  CHECK(p.com.norm() < 1e-14);
  CHECK(max_abs(p.inertia - rho / 6 * Eigen::Matrix3d::Identity()) < 1e-12 * rho);

  const Mesh moved = box({9.5, -5.5, 2.5}, {10.5, -4.5, 3.5});
  MassProperties q = props(moved, false, rho);
  CHECK(q.mass == doctest::Approx(rho).epsilon(1e-13));
  CHECK((q.com - Eigen::Vector3d(10, -5, 3)).norm() < 1e-12);
  CHECK(max_abs(q.inertia - p.inertia) < 1e-10 * rho);

  // A 1 x 2 x 3 box: I_xx = m (b^2 + c^2) / 12 ...
  MassProperties r = props(box({0, 0, 0}, {1, 2, 3}), false, 1.0);
  CHECK(r.mass == doctest::Approx(6).epsilon(1e-14));
  CHECK((r.com - Eigen::Vector3d(0.5, 1, 1.5)).norm() < 1e-13);
  CHECK(r.inertia(0, 0) == doctest::Approx(6 * 13 / 12.0).epsilon(1e-13));
  CHECK(r.inertia(1, 1) == doctest::Approx(6 * 10 / 12.0).epsilon(1e-13));
  CHECK(r.inertia(2, 2) == doctest::Approx(6 * 5 / 12.0).epsilon(1e-13));
  CHECK(std::abs(r.inertia(0, 1)) + std::abs(r.inertia(0, 2)) + std::abs(r.inertia(1, 2)) <
        1e-12);
}

TEST_CASE("right tetrahedron: products of inertia are exact") {
  Mesh t;
  t.add({0, 0, 0});
  t.add({1, 0, 0});
  t.add({0, 1, 0});
  t.add({0, 0, 1});
  t.tri(0, 2, 1);
  t.tri(0, 1, 3);
  t.tri(0, 3, 2);
  t.tri(1, 2, 3);
  MassProperties p = props(t, false, 1.0);
  CHECK(p.mass == doctest::Approx(1 / 6.0).epsilon(1e-14));
  CHECK((p.com - Eigen::Vector3d::Constant(0.25)).norm() < 1e-14);
  // S_xx = 1/60 - (1/6)(1/16) = 1/160, S_xy = 1/120 - 1/96 = -1/480.
  CHECK(p.inertia(0, 0) == doctest::Approx(2 / 160.0).epsilon(1e-13));
  CHECK(p.inertia(0, 1) == doctest::Approx(1 / 480.0).epsilon(1e-13));
  CHECK(p.inertia(1, 2) == doctest::Approx(1 / 480.0).epsilon(1e-13));
}

TEST_CASE("inside-out solid gives the same mass properties") {
  Mesh cube = box({0, 0, 0}, {1, 1, 1});
  MassProperties p = props(cube, false, 2.0);
  for (int f = 0; f < cube.nf(); ++f) std::swap(cube.f[3 * f + 1], cube.f[3 * f + 2]);
  MassProperties q = props(cube, false, 2.0);
  CHECK(q.mass == doctest::Approx(p.mass).epsilon(1e-14));
  CHECK((q.com - p.com).norm() < 1e-14);
  CHECK(max_abs(q.inertia - p.inertia) < 1e-14);
}

TEST_CASE("triangulated sphere: solid and shell match the analytic values") {
  const double r = 0.05, rho = 30, rho_a = 0.2;
  const Mesh s = icosphere(r, 4);  // 5120 triangles
  MassProperties solid = props(s, false, rho);
  const double m = rho * 4.0 / 3.0 * M_PI * r * r * r;
  CHECK(solid.mass == doctest::Approx(m).epsilon(5e-3));
  CHECK(solid.com.norm() < 1e-12 * r);
  for (int i = 0; i < 3; ++i)
    CHECK(solid.inertia(i, i) == doctest::Approx(0.4 * m * r * r).epsilon(1e-2));
  // The polyhedron's own inertia is isotropic (icosahedral symmetry) to rounding.
  CHECK(max_abs(solid.inertia - solid.inertia.trace() / 3 * Eigen::Matrix3d::Identity()) <
        1e-12 * solid.inertia.trace());

  MassProperties shell = props(s, true, rho_a);
  const double ms = rho_a * 4 * M_PI * r * r;
  CHECK(shell.mass == doctest::Approx(ms).epsilon(5e-3));
  for (int i = 0; i < 3; ++i)
    CHECK(shell.inertia(i, i) == doctest::Approx(2.0 / 3.0 * ms * r * r).epsilon(1e-2));

  // Error falls with refinement (about 4x per level): the integration itself is exact.
  const double e4 = std::abs(solid.mass / m - 1);
  const double e5 = std::abs(props(icosphere(r, 5), false, rho).mass / m - 1);
  CHECK(e5 < 0.3 * e4);
}

TEST_CASE("thin rectangular plate: exact areal mass and inertia") {
  const double w = 0.21, h = 0.297, rho_a = 0.08;
  MassProperties p = props(plate(w, h, 7), true, rho_a);
  const double m = rho_a * w * h;
  CHECK(p.mass == doctest::Approx(m).epsilon(1e-13));
  CHECK(p.com.norm() < 1e-15);
  CHECK(p.inertia(0, 0) == doctest::Approx(m * h * h / 12).epsilon(1e-12));
  CHECK(p.inertia(2, 2) == doctest::Approx(m * w * w / 12).epsilon(1e-12));
  CHECK(p.inertia(1, 1) == doctest::Approx(m * (w * w + h * h) / 12).epsilon(1e-12));
  CHECK(std::abs(p.inertia(0, 2)) < 1e-15);
}

// --- the per-face model ---------------------------------------------------------------------

TEST_CASE("plate coefficients: Wang-Birch-Dickinson fits and their closed forms") {
  for (int i = 0; i <= 90; ++i) {
    const double alpha = i * M_PI / 180, s = std::sin(alpha), c = std::cos(alpha);
    const PlateCoefficients k = plate_coefficients(s);
    CHECK(k.cd == doctest::Approx(1.4 - std::cos(2 * alpha)).epsilon(1e-12));
    CHECK(k.cl == doctest::Approx(1.2 * std::sin(2 * alpha)).scale(1).epsilon(1e-12));
    CHECK(k.cn == doctest::Approx(s * (2.8 - 0.4 * s * s)).scale(1).epsilon(1e-12));
    CHECK(k.ca == doctest::Approx(0.4 * c * c * c).scale(1).epsilon(1e-12));
    CHECK(k.e == doctest::Approx(0.25 * c).scale(1).epsilon(1e-12));
  }
  const PlateCoefficients broadside = plate_coefficients(1);
  CHECK(broadside.cd == doctest::Approx(kDragBroadside));
  CHECK(broadside.cn == doctest::Approx(2.4));
  CHECK(std::abs(broadside.ca) < 1e-12);
}

TEST_CASE("flat square plate: face-on 2.4 area along d, edge-on no normal force") {
  const double L = 0.1, area = L * L;
  auto fm = model(plate(L, L, 6), false);
  Eigen::Vector3d f, t;
  for (double sign : {1.0, -1.0}) {
    const Eigen::Vector3d d(0, sign, 0);
    fm->loads(d, f, t);
    CHECK((f - 2.4 * area * d).norm() < 1e-15);
    CHECK(t.norm() < 1e-16);  // symmetric plate face-on: no torque
  }
  for (const Eigen::Vector3d d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.6, 0, 0.8)}) {
    fm->loads(d, f, t);
    CHECK(std::abs(f.y()) < 1e-16);
    CHECK((f - 0.4 * area * d).norm() < 1e-15);  // C_A = 0.4: skin-friction-like drag
    CHECK(t.norm() < 1e-16);  // force in the plane through the centroid
  }
}

TEST_CASE("oblique plate: drag along +d, lift away from the wetted side, turns broadside") {
  const double L = 0.1, area = L * L;
  auto fm = model(plate(L, L, 6), false);
  for (int deg = 5; deg < 90; deg += 10) {
    const double alpha = deg * M_PI / 180;
    const Eigen::Vector3d d(std::cos(alpha), std::sin(alpha), 0);  // air up and along +x
    Eigen::Vector3d f, t;
    fm->loads(d, f, t);
    const PlateCoefficients k = plate_coefficients(std::sin(alpha));
    CHECK(f.dot(d) == doctest::Approx(area * k.cd).epsilon(1e-12));
    const Eigen::Vector3d lift_dir(-std::sin(alpha), std::cos(alpha), 0);
    CHECK(f.dot(lift_dir) == doctest::Approx(area * k.cl).epsilon(1e-12));
    CHECK(f.dot(lift_dir) > 0);  // the plate is pushed up, away from its lower (wetted) side
    // Centre of pressure upstream (-x) by e c = 0.25 cos(alpha) L: the upward normal force
    // there pitches the leading edge up, toward broadside: torque about -z.
    CHECK(t.z() == doctest::Approx(-0.25 * std::cos(alpha) * L * area * k.cn).epsilon(1e-12));
    CHECK(std::abs(t.x()) + std::abs(t.y()) < 1e-16);
  }
}

TEST_CASE("closed sphere: isotropic drag along +d, no torque, C_D = 32/15 in the limit") {
  const double r = 0.05;
  const Mesh s = icosphere(r, 3);  // 1280 triangles
  const int m = 500;
  std::vector<double> force(3 * m), torque(3 * m), dirs(3 * m);
  double c_rot[3];
  REQUIRE(hh_sample_mesh_fields(s.v.data(), s.nv(), s.f.data(), s.nf(), 1, m, force.data(),
                                torque.data(), c_rot) == HH_OK);
  fibonacci_samples(m, dirs.data());
  double mean = 0, lo = 1e9, hi = -1e9, worst_side = 0, worst_torque = 0;
  for (int i = 0; i < m; ++i) {
    const Eigen::Vector3d d(&dirs[3 * i]), f(&force[3 * i]), t(&torque[3 * i]);
    const double along = f.dot(d);
    mean += along / m;
    lo = std::min(lo, along);
    hi = std::max(hi, along);
    worst_side = std::max(worst_side, (f - along * d).norm() / along);
    worst_torque = std::max(worst_torque, t.norm() / (along * r));
  }
  const double cd = mean / (M_PI * r * r);
  MESSAGE("icosphere level 3: C_D = " << cd << ", spread " << (hi - lo) / mean
                                      << ", side force " << worst_side << ", torque "
                                      << worst_torque);
  CHECK((hi - lo) / mean < 0.01);
  CHECK(worst_side < 0.01);
  CHECK(worst_torque < 0.01);
  CHECK(cd == doctest::Approx(32.0 / 15.0).epsilon(0.02));
  CHECK(c_rot[0] == doctest::Approx(c_rot[1]).epsilon(1e-3));
  CHECK(c_rot[0] == doctest::Approx(c_rot[2]).epsilon(1e-3));
  // c_rot of a sphere: 2.4 * integral of (r sin theta)^3 dA = 2.4 r^5 2 pi (3 pi / 8 ... )
  // = 2.4 * 2 pi r^5 * integral_0^pi sin^4 = 2.4 * 2 pi r^5 * 3 pi / 8, to discretisation.
  const double c_rot_sphere = kDragBroadside * 2 * M_PI * std::pow(r, 5) * 3 * M_PI / 8;
  CHECK(c_rot[0] == doctest::Approx(c_rot_sphere).epsilon(0.02));

  // The same mesh inside out gives the same field (normals are flipped by orientation).
  Mesh flipped = s;
  for (int f = 0; f < flipped.nf(); ++f) std::swap(flipped.f[3 * f + 1], flipped.f[3 * f + 2]);
  std::vector<double> force2(3 * m), torque2(3 * m);
  double c_rot2[3];
  REQUIRE(hh_sample_mesh_fields(flipped.v.data(), flipped.nv(), flipped.f.data(), flipped.nf(),
                                1, m, force2.data(), torque2.data(), c_rot2) == HH_OK);
  double diff = 0;
  for (int i = 0; i < 3 * m; ++i) diff = std::max(diff, std::abs(force2[i] - force[i]));
  CHECK(diff < 1e-15);
}

TEST_CASE("centrally symmetric icosphere: c_F(d) = (8/15) A d exactly, even along the axes") {
  // Windward sums of even functions of n are half the total sums on a centrally symmetric
  // mesh, and sum a n n^T = (A/3) 1 by icosahedral symmetry, so the per-face force
  // a (0.4 (1 - (d.n)^2) d + 2.4 (d.n) n) sums to (8/15) A d. The axis directions have faces
  // exactly edge-on (d.n = 0), which count half.
  const Mesh s = icosphere(0.05, 3);
  const double area = props(s, true, 1.0).mass;
  auto fm = model(s, true);
  std::vector<Eigen::Vector3d> dirs = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}};
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  for (int i = 0; i < 50; ++i) dirs.push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
  double worst = 0;
  for (const Eigen::Vector3d& d : dirs) {
    Eigen::Vector3d f, t;
    fm->loads(d, f, t);
    worst = std::max(worst, (f - 8.0 / 15.0 * area * d).norm() / (8.0 / 15.0 * area));
  }
  CHECK(worst < 1e-13);
}

TEST_CASE("closed sphere C_D converges to 32/15") {
  const double r = 1;
  auto fm = model(icosphere(r, 5), true);
  Eigen::Vector3d f, t;
  const Eigen::Vector3d d = Eigen::Vector3d(0.3, 0.5, -0.81).normalized();
  fm->loads(d, f, t);
  // The inscribed polyhedron's projected area is a little under pi r^2.
  CHECK(f.dot(d) / (M_PI * r * r) == doctest::Approx(32.0 / 15.0).epsilon(3e-3));
}

TEST_CASE("c_rot sums C_D,90 a |r_perp|^3 over faces") {
  Mesh tri;
  tri.add({1, 0, 0});
  tri.add({2, 0, 0});
  tri.add({1, 0, 1});
  tri.tri(0, 1, 2);
  auto fm = model(tri, false);
  const Eigen::Vector3d c(4.0 / 3, 0, 1.0 / 3);  // centroid, area 1/2
  const Eigen::Vector3d& k = fm->rotational_drag();
  CHECK(k.x() == doctest::Approx(2.4 * 0.5 * std::pow(c.z(), 3)));
  CHECK(k.y() == doctest::Approx(2.4 * 0.5 * std::pow(std::hypot(c.x(), c.z()), 3)));
  CHECK(k.z() == doctest::Approx(2.4 * 0.5 * std::pow(c.x(), 3)));
}

TEST_CASE("chord table agrees with brute force") {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  for (const Mesh& m : {icosphere(0.05, 3), plate(0.06, 0.04, 5), box({0, 0, 0}, {1, 2, 3})}) {
    ExtentTable table(m.view());
    double worst = 0, size = 0;
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector3d t = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      const double exact = table.extent_brute_force(t), fast = table.extent(t);
      CHECK(fast <= exact + 1e-15);
      worst = std::max(worst, exact - fast);
      size = std::max(size, exact);
    }
    MESSAGE("chord table worst shortfall " << worst / size << " of the largest extent");
    CHECK(worst < 1e-3 * size);
  }
}

// --- validation -----------------------------------------------------------------------------

TEST_CASE("bad meshes are refused with a message and nothing written") {
  const Mesh cube = box({0, 0, 0}, {1, 1, 1});
  double mass = -1, com[3] = {-1, -1, -1}, inertia[9] = {};
  auto expect = [&](int status, const char* needle) {
    CHECK(status == HH_BAD_ARGUMENT);
    const std::string message = hh_last_error();
    CHECK_MESSAGE(message.find(needle) != std::string::npos, message);
    CHECK(mass == -1);
  };
  expect(hh_mass_properties(cube.v.data(), cube.nv(), cube.f.data(), 0, 0, 1, &mass, com,
                            inertia),
         "no triangles");
  Mesh bad = cube;
  bad.f[5] = 8;
  expect(hh_mass_properties(bad.v.data(), bad.nv(), bad.f.data(), bad.nf(), 0, 1, &mass, com,
                            inertia),
         "out of range");
  bad = cube;
  bad.f[5] = -1;
  expect(hh_mass_properties(bad.v.data(), bad.nv(), bad.f.data(), bad.nf(), 0, 1, &mass, com,
                            inertia),
         "out of range");
  bad = cube;
  bad.v[4] = std::nan("");
  expect(hh_mass_properties(bad.v.data(), bad.nv(), bad.f.data(), bad.nf(), 1, 1, &mass, com,
                            inertia),
         "non-finite");
  bad = cube;
  bad.v[6] = INFINITY;
  expect(hh_mass_properties(bad.v.data(), bad.nv(), bad.f.data(), bad.nf(), 0, 1, &mass, com,
                            inertia),
         "non-finite");
  // All vertices on a line: zero area.
  Mesh line;
  for (int i = 0; i < 4; ++i) line.add({double(i), 2.0 * i, 0});
  line.tri(0, 1, 2);
  line.tri(1, 2, 3);
  expect(hh_mass_properties(line.v.data(), line.nv(), line.f.data(), line.nf(), 1, 1, &mass,
                            com, inertia),
         "degenerate");
  // An open box (one face missing) is no solid.
  Mesh open = cube;
  open.f.resize(open.f.size() - 6);
  expect(hh_mass_properties(open.v.data(), open.nv(), open.f.data(), open.nf(), 0, 1, &mass,
                            com, inertia),
         "not closed");
  // ... but a fine thin shell.
  CHECK(hh_mass_properties(open.v.data(), open.nv(), open.f.data(), open.nf(), 1, 1, &mass,
                           com, inertia) == HH_OK);
  CHECK(mass == doctest::Approx(5));
  mass = -1;
  // A closed but flat "solid" (two triangles back to back) encloses no volume.
  Mesh flat;
  flat.add({0, 0, 0});
  flat.add({1, 0, 0});
  flat.add({0, 1, 0});
  flat.tri(0, 1, 2);
  flat.tri(0, 2, 1);
  expect(hh_mass_properties(flat.v.data(), flat.nv(), flat.f.data(), flat.nf(), 0, 1, &mass,
                            com, inertia),
         "no volume");
  expect(hh_mass_properties(cube.v.data(), cube.nv(), cube.f.data(), cube.nf(), 0, 0, &mass,
                            com, inertia),
         "density");
  expect(hh_mass_properties(cube.v.data(), cube.nv(), cube.f.data(), cube.nf(), 1, NAN, &mass,
                            com, inertia),
         "density");
  expect(hh_mass_properties(nullptr, 0, nullptr, 0, 1, 1, &mass, com, inertia), "no triangles");

  // The sampler refuses the same meshes, and bad sample counts, writing nothing.
  std::vector<double> force(30, 7.0), torque(30, 7.0);
  double c_rot[3] = {7, 7, 7};
  CHECK(hh_sample_mesh_fields(open.v.data(), open.nv(), open.f.data(), open.nf(), 1, 10,
                              force.data(), torque.data(), c_rot) == HH_BAD_ARGUMENT);
  CHECK(std::string(hh_last_error()).find("not closed") != std::string::npos);
  CHECK(hh_sample_mesh_fields(line.v.data(), line.nv(), line.f.data(), line.nf(), 0, 10,
                              force.data(), torque.data(), c_rot) == HH_BAD_ARGUMENT);
  CHECK(std::string(hh_last_error()).find("degenerate") != std::string::npos);
  CHECK(hh_sample_mesh_fields(cube.v.data(), cube.nv(), cube.f.data(), cube.nf(), 1, 0,
                              force.data(), torque.data(), c_rot) == HH_BAD_ARGUMENT);
  CHECK(std::string(hh_last_error()).find("samples") != std::string::npos);
  bad = cube;
  bad.f[0] = 99;
  CHECK(hh_sample_mesh_fields(bad.v.data(), bad.nv(), bad.f.data(), bad.nf(), 0, 10,
                              force.data(), torque.data(), c_rot) == HH_BAD_ARGUMENT);
  CHECK(std::string(hh_last_error()).find("out of range") != std::string::npos);
  // A huge mesh (over kMaxSampledFaces triangles) is refused by the sampler, not by the
  // (linear-cost) mass properties.
  Mesh huge = plate(1, 1, 320);  // 204 800 triangles
  REQUIRE(huge.nf() > kMaxSampledFaces);
  CHECK(hh_sample_mesh_fields(huge.v.data(), huge.nv(), huge.f.data(), huge.nf(), 0, 10,
                              force.data(), torque.data(), c_rot) == HH_BAD_ARGUMENT);
  CHECK(std::string(hh_last_error()).find("simplify") != std::string::npos);
  for (double x : force) CHECK(x == 7.0);
  CHECK(c_rot[0] == 7.0);
  CHECK(hh_mass_properties(huge.v.data(), huge.nv(), huge.f.data(), huge.nf(), 1, 1, &mass, com,
                           inertia) == HH_OK);
}

// --- the shipped meshes -----------------------------------------------------------------------

TEST_CASE("shipped preset meshes load, have sane mass properties and finite fields") {
  struct Expect {
    const char* name;
    bool thin;
    double density;
  };
  const Expect meshes[] = {{"leaf", true, 0.15},      {"paper", true, 0.08},
                           {"card", true, 0.3},       {"umbrella", true, 0.15},
                           {"hat", true, 0.8},        {"maple-seed", true, 0.06},
                           {"sphere", false, 30}};
  for (const Expect& e : meshes) {
    Mesh m;
    const std::string path = std::string(HEDGEHOG_PUBLIC_DIR) + "/meshes/" + e.name + ".obj";
    REQUIRE_MESSAGE(read_obj(path, m), path);
    CHECK(m.nf() <= 2500);
    MassProperties p = props(m, e.thin, e.density);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(p.inertia);
    CHECK(eig.eigenvalues().minCoeff() > 0);
    // Centre the mesh on its centre of mass, as the preset loader does.
    for (int i = 0; i < m.nv(); ++i)
      for (int c = 0; c < 3; ++c) m.v[3 * i + c] -= p.com[c];
    const int samples = 500;
    std::vector<double> force(3 * samples), torque(3 * samples);
    double c_rot[3];
    REQUIRE(hh_sample_mesh_fields(m.v.data(), m.nv(), m.f.data(), m.nf(), e.thin ? 0 : 1,
                                  samples, force.data(), torque.data(), c_rot) == HH_OK);
    bool finite = true;
    for (int i = 0; i < 3 * samples; ++i)
      finite = finite && std::isfinite(force[i]) && std::isfinite(torque[i]);
    CHECK(finite);
    CHECK(c_rot[0] > 0);
    CHECK(c_rot[1] > 0);
    CHECK(c_rot[2] > 0);
    MESSAGE(std::string(e.name) << ": " << m.nf() << " triangles, mass " << p.mass << " kg");
    if (!e.thin) {  // the foam ball: c_F(d) = (8/15) A d (OBJ rounding: 1e-6)
      const double area = props(m, true, 1.0).mass;
      std::vector<double> dirs(3 * samples);
      fibonacci_samples(samples, dirs.data());
      double worst = 0;
      for (int i = 0; i < samples; ++i) {
        const Eigen::Vector3d d(&dirs[3 * i]), f(&force[3 * i]);
        worst = std::max(worst, (f - 8.0 / 15.0 * area * d).norm() / (8.0 / 15.0 * area));
      }
      CHECK(worst < 1e-5);
      const double r = 0.05;
      MESSAGE("sphere.obj: C_D = " << 8.0 / 15.0 * area / (M_PI * r * r) << " on pi r^2, r = "
                                    << r);
    }
  }
}
