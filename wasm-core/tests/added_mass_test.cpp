// Mesh estimates of the terms beyond OmniAD: Carlson's R_D, the equivalent-ellipsoid added
// mass against vectors/added_mass.json and Lamb's closed forms, and the strip estimate of the
// rotational-lift coefficients against the elliptic plate's c_R = pi 16/3 (a b^2, 0, a^2 b).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "bindings/hedgehog_api.h"
#include "presets/added_mass.h"
#include "presets/carlson.h"
#include "presets/rotational_lift.h"
#include "test_meshes.h"
#include "vector_reader.h"

using namespace hedgehog;
using hedgehog_test::Mesh;

namespace {
constexpr double kRho = 1.225;

// A closed lat-long ellipsoid with poles on +-y and equator vertices on the x and z axes,
// so that its extents along x, y, z are exactly 2 a.
Mesh ellipsoid_mesh(const Eigen::Vector3d& a, int rings = 48, int sectors = 96) {
  Mesh m;
  const int top = m.add(Eigen::Vector3d(0, a[1], 0));
  for (int i = 1; i < rings; ++i) {
    const double th = M_PI * i / rings;
    for (int j = 0; j < sectors; ++j) {
      const double ph = 2 * M_PI * j / sectors;
      m.add(Eigen::Vector3d(a[0] * std::sin(th) * std::cos(ph), a[1] * std::cos(th),
                            a[2] * std::sin(th) * std::sin(ph)));
    }
  }
  const int bottom = m.add(Eigen::Vector3d(0, -a[1], 0));
  const auto at = [&](int i, int j) { return 1 + (i - 1) * sectors + (j % sectors); };
  for (int j = 0; j < sectors; ++j) {
    m.tri(top, at(1, j + 1), at(1, j));
    m.tri(bottom, at(rings - 1, j), at(rings - 1, j + 1));
    for (int i = 1; i + 1 < rings; ++i) {
      m.tri(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      m.tri(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  }
  return m;
}

// A flat elliptic plate in the xz-plane (normal y), semi-axes a (x) and b (z), a fan of
// `n` boundary points starting on +x.
Mesh elliptic_plate(double a, double b, int n = 720) {
  Mesh m;
  const int centre = m.add(Eigen::Vector3d::Zero());
  for (int j = 0; j < n; ++j) {
    const double ph = 2 * M_PI * j / n;
    m.add(Eigen::Vector3d(a * std::cos(ph), 0, b * std::sin(ph)));
  }
  for (int j = 0; j < n; ++j) m.tri(centre, 1 + j, 1 + (j + 1) % n);
  return m;
}

void rotate(Mesh& m, const Eigen::Matrix3d& r) {
  for (int i = 0; i < m.nv(); ++i) {
    Eigen::Map<Eigen::Vector3d> p(m.v.data() + 3 * i);
    p = r * Eigen::Vector3d(p);
  }
}

Eigen::Matrix3d mesh_added(const Mesh& m, bool thin, Eigen::Matrix3d* rotational = nullptr) {
  double a[9], b[9];
  REQUIRE(hh_added_mass(m.v.data(), m.nv(), m.f.data(), m.nf(), thin, kRho, a, b) == HH_OK);
  if (rotational) *rotational = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(b);
  return Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a);
}

double relative(double got, double want) {
  return want == 0 ? std::abs(got) : std::abs(got - want) / std::abs(want);
}
}  // namespace

TEST_CASE("carlson R_D: Carlson's test values, homogeneity and R_D(r, r, r) = r^-3/2") {
  // Carlson (1995), table of test values.
  CHECK(relative(carlson_rd(0, 2, 1), 1.7972103521034) < 1e-12);
  CHECK(relative(carlson_rd(2, 3, 4), 0.16510527294261) < 1e-12);
  CHECK(relative(carlson_rd(4, 4, 4), 0.125) < 1e-15);
  CHECK(relative(carlson_rd(2e-6, 3e-6, 4e-6), 0.16510527294261 * std::pow(1e-6, -1.5)) < 1e-12);
  CHECK(std::isnan(carlson_rd(0, 0, 1)));
  CHECK(std::isnan(carlson_rd(1, 1, 0)));
}

TEST_CASE("added mass: the ellipsoid coefficients of vectors/added_mass.json") {
  const std::string text = hedgehog_test::read_text(std::string(HEDGEHOG_VECTORS_DIR) +
                                                    "/added_mass.json");
  const double rho = hedgehog_test::json_numbers(text, "density")[0];
  for (int c = 0; c < 5; ++c) {
    const auto a = hedgehog_test::json_numbers(text, "semiAxes", c);
    const auto ta = hedgehog_test::json_numbers(text, "translational", c);
    const auto ra = hedgehog_test::json_numbers(text, "rotational", c);
    Eigen::Vector3d t, r;
    ellipsoid_added_mass(Eigen::Vector3d(a[0], a[1], a[2]), rho, t, r);
    const double tol = c == 1 ? 1e-6 : 1e-9;  // the thin disk: its limit
    for (int i = 0; i < 3; ++i) {
      CAPTURE(c);
      CAPTURE(i);
      CHECK(relative(t[i], ta[i]) < tol);
      CHECK(relative(r[i], ra[i]) < tol);
    }
  }
}

TEST_CASE("added mass: Lamb's closed forms for the sphere and the thin disk") {
  const double r = 0.07;
  Eigen::Vector3d t, b;
  ellipsoid_added_mass(Eigen::Vector3d(r, r, r), kRho, t, b);
  for (int i = 0; i < 3; ++i) {
    CHECK(relative(t[i], 0.5 * kRho * 4.0 / 3 * M_PI * r * r * r) < 1e-14);
    CHECK(b[i] == 0);
  }
  ellipsoid_added_mass(Eigen::Vector3d(r, 1e-9 * r, r), kRho, t, b);
  CHECK(relative(t[1], 8.0 / 3 * kRho * r * r * r) < 1e-6);
  CHECK(relative(b[0], 16.0 / 45 * kRho * std::pow(r, 5)) < 1e-6);
  CHECK(relative(b[2], 16.0 / 45 * kRho * std::pow(r, 5)) < 1e-6);
  CHECK(t[0] < 1e-8 * t[1]);  // edgewise, a disk carries almost no air
  CHECK(b[1] == 0);           // nor about its axis of symmetry
}

TEST_CASE("added mass from a mesh: the equivalent ellipsoid, rotated back to the body frame") {
  const Eigen::Vector3d semi(0.1, 0.05, 0.02);
  Eigen::Vector3d t, b;
  ellipsoid_added_mass(semi, kRho, t, b);
  Mesh m = ellipsoid_mesh(semi);
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  rotate(m, r);
  Eigen::Matrix3d rotational;
  const Eigen::Matrix3d translational = mesh_added(m, false, &rotational);
  const Eigen::Matrix3d want_t = r * t.asDiagonal() * r.transpose();
  const Eigen::Matrix3d want_b = r * b.asDiagonal() * r.transpose();
  // The mesh's extents are the semi-axes exactly; its principal axes those of the ellipsoid.
  CHECK((translational - want_t).norm() < 1e-9 * want_t.norm());
  CHECK((rotational - want_b).norm() < 1e-9 * want_b.norm());
  CHECK((translational - translational.transpose()).norm() == 0);

  // A thin circular disk (a shell, thickness floored at 1e-3 of its radius).
  const double radius = 0.05;
  const Mesh disk = elliptic_plate(radius, radius);
  Eigen::Matrix3d disk_rot;
  const Eigen::Matrix3d disk_t = mesh_added(disk, true, &disk_rot);
  CHECK(relative(disk_t(1, 1), 8.0 / 3 * kRho * std::pow(radius, 3)) < 2e-3);
  CHECK(relative(disk_rot(0, 0), 16.0 / 45 * kRho * std::pow(radius, 5)) < 3e-3);
  CHECK(relative(disk_rot(2, 2), 16.0 / 45 * kRho * std::pow(radius, 5)) < 3e-3);
  CHECK(std::abs(disk_t(0, 1)) < 1e-12 * disk_t(1, 1));

  // The leaf's ellipse as a plate: exactly the ellipsoid (0.03, 3e-5, 0.02).
  const Mesh leaf = elliptic_plate(0.03, 0.02);
  ellipsoid_added_mass(Eigen::Vector3d(0.03, 3e-5, 0.02), kRho, t, b);
  Eigen::Matrix3d leaf_rot;
  const Eigen::Matrix3d leaf_t = mesh_added(leaf, true, &leaf_rot);
  for (int i = 0; i < 3; ++i) {
    CHECK(relative(leaf_t(i, i), t[i]) < 1e-9);
    CHECK(relative(leaf_rot(i, i), b[i]) < 1e-9);
  }

  // Refusals name what is wrong and write nothing.
  double a9[9] = {7}, b9[9] = {7};
  CHECK(hh_added_mass(m.v.data(), m.nv(), m.f.data(), m.nf(), 0, 1e6, a9, b9) ==
        HH_BAD_ARGUMENT);
  CHECK(std::string(hh_last_error()) ==
        "density: 1000000 is out of range, must be in [0, 1500] kg/m^3");
  CHECK(hh_added_mass(m.v.data(), m.nv(), m.f.data(), m.nf(), 0, NAN, a9, b9) ==
        HH_BAD_ARGUMENT);
  const int bad[3] = {0, 1, 100000};
  CHECK(hh_added_mass(m.v.data(), m.nv(), bad, 1, 1, kRho, a9, b9) == HH_BAD_ARGUMENT);
  CHECK(a9[0] == 7);
  CHECK(b9[0] == 7);
}

TEST_CASE("rotational lift from a mesh: the elliptic plate's pi 16/3 (a b^2, 0, a^2 b)") {
  const double a = 0.03, b = 0.02;
  const Eigen::Vector3d want = M_PI * 16.0 / 3 * Eigen::Vector3d(a * b * b, 0, a * a * b);
  Mesh plate = elliptic_plate(a, b);
  double c[3];
  REQUIRE(hh_rotational_lift(plate.v.data(), plate.nv(), plate.f.data(), plate.nf(), c) ==
          HH_OK);
  // The 720-gon's own area is short of the ellipse's by 1.3e-5.
  CHECK(relative(c[0], want[0]) < 1e-4);
  CHECK(relative(c[2], want[2]) < 1e-4);
  CHECK(std::abs(c[1]) < 1e-12 * want[0]);

  // Turned a quarter turn about its normal: the coefficients swap axes.
  rotate(plate, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix());
  REQUIRE(hh_rotational_lift(plate.v.data(), plate.nv(), plate.f.data(), plate.nf(), c) ==
          HH_OK);
  CHECK(relative(c[0], want[2]) < 1e-4);
  CHECK(relative(c[2], want[0]) < 1e-4);

  // A rectangle 2a x 2b (x, z) of two triangles, then with every triangle doubled: the
  // chord is the union's, so the overlap counts once. About x: pi integral (2b)^2 ds = 8 pi a b^2.
  Mesh rect;
  rect.add(Eigen::Vector3d(-a, 0, -b));
  rect.add(Eigen::Vector3d(a, 0, -b));
  rect.add(Eigen::Vector3d(a, 0, b));
  rect.add(Eigen::Vector3d(-a, 0, b));
  rect.tri(0, 1, 2);
  rect.tri(0, 2, 3);
  Eigen::Vector3d cr;
  REQUIRE(mesh_rotational_lift(rect.view(), cr) == "");
  CHECK(relative(cr[0], 8 * M_PI * a * b * b) < 1e-12);
  CHECK(relative(cr[2], 8 * M_PI * a * a * b) < 1e-12);
  rect.tri(0, 1, 3);
  rect.tri(1, 2, 3);
  Eigen::Vector3d doubled;
  REQUIRE(mesh_rotational_lift(rect.view(), doubled) == "");
  CHECK(relative(doubled[0], cr[0]) < 1e-12);

  // The shipped leaf (a gently domed 6 x 4 cm ellipse): close to the flat ellipse's value.
  Mesh leaf;
  REQUIRE(hedgehog_test::read_obj(std::string(HEDGEHOG_PUBLIC_DIR) + "/meshes/leaf.obj", leaf));
  REQUIRE(hh_rotational_lift(leaf.v.data(), leaf.nv(), leaf.f.data(), leaf.nf(), c) == HH_OK);
  MESSAGE("leaf.obj c_R = " << c[0] << ", " << c[1] << ", " << c[2] << " (flat ellipse "
                            << want.transpose() << ")");
  CHECK(relative(c[0], want[0]) < 0.05);
  CHECK(relative(c[2], want[2]) < 0.05);
  CHECK(std::abs(c[1]) < 1e-3 * want[0]);
}
