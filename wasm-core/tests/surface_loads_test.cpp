// The loads of rotation beyond the strip model: the surface panels' coupling
// (sim/surface_loads.h, presets/surface_panels.h) and the finite body's rotational lift
// (presets/rotational_lift.h).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "presets/rotational_lift.h"
#include "presets/surface_panels.h"
#include "sim/surface_loads.h"
#include "test_meshes.h"

using namespace hedgehog;
using hedgehog_test::Mesh;

namespace {
// A flat lx x lz plate on y = 0 (an n x n grid of cells), centred at the origin.
Mesh plate(double lx, double lz, int n) {
  Mesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      m.add(Eigen::Vector3d(-lx / 2 + lx * i / n, 0, -lz / 2 + lz * j / n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
      m.tri(a, c, b);
      m.tri(b, c, d);
    }
  return m;
}

SurfacePanels panels_of(const Mesh& m, bool closed = false) {
  double rows[6 * kMaxSurfacePanels];
  int count = 0;
  REQUIRE(mesh_surface_panels(m.view(), closed, rows, count) == "");
  SurfacePanels p;
  p.set(rows, count, closed);
  return p;
}

// The plate law on one panel, written out with the angle of attack (model.md's face force).
Vec3 face_law(const Vec3& u, const Vec3& n, double area, double rho) {
  const double s = u.norm();
  if (s < 1e-12) return Vec3::Zero();
  const Vec3 d = u / s;
  const double sin_a = std::abs(d.dot(n)), cos_a = std::sqrt(std::max(0.0, 1 - sin_a * sin_a));
  const double cd = 1.4 - std::cos(2 * std::asin(sin_a)), cl = 1.2 * std::sin(2 * std::asin(sin_a));
  const double cn = cd * sin_a + cl * cos_a, ca = cd * cos_a - cl * sin_a;
  const Vec3 perp = d - d.dot(n) * n;
  const Vec3 t = perp.norm() > 1e-12 ? Vec3(perp.normalized()) : Vec3::Zero();
  const double sign = d.dot(n) > 0 ? 1 : (d.dot(n) < 0 ? -1 : 0);
  return 0.5 * rho * s * s * area * (cn * sign * n + ca * t);
}
}  // namespace

TEST_CASE("surface panels: a square plate becomes 16 cells holding its area") {
  const Mesh m = plate(0.04, 0.04, 8);
  const SurfacePanels p = panels_of(m);
  CHECK(p.count == kMaxSurfacePanels);
  double area = 0, second = 0;
  for (int k = 0; k < p.count; ++k) {
    area += p.area[k];
    second += p.area[k] * p.rx[k] * p.rx[k];
    CHECK(std::abs(std::abs(p.ny[k]) - 1) < 1e-12);
  }
  CHECK(std::abs(area - 0.04 * 0.04) < 1e-15);
  // int x^2 da of the square is L^4 / 12; 4 cells a side keep all but about 1/16 of it (the
  // cuts fall between triangles, not exactly at the quarters).
  const double exact = std::pow(0.04, 4) / 12;
  CHECK(std::abs(second / exact - 15.0 / 16) < 0.01);
}

TEST_CASE("surface coupling: zero without rotation and in still air, the decomposition exact") {
  const SurfacePanels p = panels_of(plate(0.06, 0.02, 6));
  const double rho = 1.225;
  Vec3 f = Vec3::Zero(), t = Vec3::Zero();
  add_surface_coupling(p, rho, Vec3(0.1, 0.8, -0.2), Vec3::Zero(), f, t);
  CHECK(f.norm() == 0);
  CHECK(t.norm() == 0);
  add_surface_coupling(p, rho, Vec3::Zero(), Vec3(3, -1, 2), f, t);
  CHECK(f.norm() == 0);
  CHECK(t.norm() == 0);
  // Against the face law with angles: sum F(u - w x r) - F(u) - F(-w x r).
  const Vec3 u(0.3, 0.9, -0.1), w(4, 1.5, -7);
  Vec3 want_f = Vec3::Zero(), want_t = Vec3::Zero();
  for (int k = 0; k < p.count; ++k) {
    const Vec3 r(p.rx[k], p.ry[k], p.rz[k]), n(p.nx[k], p.ny[k], p.nz[k]);
    const Vec3 moving = w.cross(r);
    const Vec3 df = face_law(u - moving, n, p.area[k], rho) - face_law(u, n, p.area[k], rho) -
                    face_law(-moving, n, p.area[k], rho);
    want_f += df;
    want_t += r.cross(df);
  }
  add_surface_coupling(p, rho, u, w, f, t);
  CHECK((f - want_f).norm() < 1e-12 * want_f.norm() + 1e-18);
  CHECK((t - want_t).norm() < 1e-12 * want_t.norm() + 1e-18);
  CHECK(t.norm() > 0);
}

TEST_CASE("surface coupling: a plate falling broadside that pitches is damped, ~V omega int r^2") {
  const double lx = 0.06, lz = 0.02, rho = 1.225, V = 1.0, omega = 0.5;
  const SurfacePanels p = panels_of(plate(lx, lz, 12));
  Vec3 f = Vec3::Zero(), t = Vec3::Zero();
  // Falling along -y: the air streams along +y. Pitching about z.
  add_surface_coupling(p, rho, Vec3(0, V, 0), Vec3(0, 0, omega), f, t);
  CHECK(t[2] * omega < 0);  // the torque opposes the rotation
  // Small omega r / V: the linear coupling 1/2 rho 4.8 V omega int x^2 da (the panels keep
  // 15/16 of int x^2 da), less the still-air part the coupling leaves to c_rot.
  double second = 0;
  for (int k = 0; k < p.count; ++k) second += p.area[k] * p.rx[k] * p.rx[k];
  const double linear = 0.5 * rho * 4.8 * V * omega * second;
  CHECK(std::abs(-t[2] / linear - 1) < 0.05);
}

TEST_CASE("rotational lift of a finite body: Helmbold's factor, thickness factor") {
  CHECK(finite_span_factor(0) == 0);
  CHECK(std::abs(finite_span_factor(1e9) - 1) < 1e-8);
  const double disk_ar = 4 / M_PI;
  CHECK(std::abs(finite_span_factor(disk_ar) - disk_ar / (2 + std::sqrt(disk_ar * disk_ar + 4))) <
        1e-15);
  CHECK(thickness_factor(0, 1) == 1);
  CHECK(thickness_factor(1, 1) == 0);
  CHECK(thickness_factor(2, 1) == 0);
  // A rectangle L x W (x, z) has about x: strip pi L W^2, span L, S = L W: AR = L / W.
  const double L = 0.12, W = 0.02;
  const Mesh m = plate(L, W, 12);
  Eigen::Vector3d strip, finite;
  REQUIRE(mesh_rotational_lift(m.view(), strip) == "");
  REQUIRE(mesh_body_rotational_lift(m.view(), true, finite) == "");
  CHECK(std::abs(finite[0] / strip[0] - finite_span_factor(L / W)) < 1e-6);
  CHECK(std::abs(finite[2] / strip[2] - finite_span_factor(W / L)) < 1e-6);
  CHECK(finite[1] == 0);
}
