// The loads of rotation beyond the strip model: the surface panels' coupling
// (sim/surface_loads.h, presets/surface_panels.h) and the finite body's rotational lift
// (presets/rotational_lift.h).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "presets/rotational_lift.h"
#include "presets/surface_panels.h"
#include "sim/loads.h"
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

// The windward stagnation pressure on one panel, written out with the angle of attack: the
// air of speed s meets the face at sin(alpha) = |d.n| and pushes it along the stream's side
// of n with the pressure 1/2 rho (s sin alpha)^2.
Vec3 stagnation(const Vec3& u, const Vec3& n, double area, double rho) {
  const double s = u.norm();
  if (s < 1e-12) return Vec3::Zero();
  const double sin_a = std::abs(u.dot(n)) / s;
  const double side = u.dot(n) > 0 ? 1 : -1;
  return 0.5 * rho * area * (s * sin_a) * (s * sin_a) * side * n;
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
  // Against the stagnation law with angles: sum F(u - w x r) - F(u) - F(-w x r).
  const Vec3 u(0.3, 0.9, -0.1), w(4, 1.5, -7);
  Vec3 want_f = Vec3::Zero(), want_t = Vec3::Zero();
  for (int k = 0; k < p.count; ++k) {
    const Vec3 r(p.rx[k], p.ry[k], p.rz[k]), n(p.nx[k], p.ny[k], p.nz[k]);
    const Vec3 moving = w.cross(r);
    const Vec3 df = stagnation(u - moving, n, p.area[k], rho) - stagnation(u, n, p.area[k], rho) -
                    stagnation(-moving, n, p.area[k], rho);
    want_f += df;
    want_t += r.cross(df);
  }
  add_surface_coupling(p, rho, u, w, f, t);
  CHECK((f - want_f).norm() < 1e-12 * want_f.norm() + 1e-18);
  CHECK((t - want_t).norm() < 1e-12 * want_t.norm() + 1e-18);
  CHECK(t.norm() > 0);
}

TEST_CASE("surface coupling: a plate falling broadside that pitches is damped, rho V omega int r^2") {
  const double lx = 0.06, lz = 0.02, rho = 1.225, V = 1.0, omega = 0.5;
  const SurfacePanels p = panels_of(plate(lx, lz, 12));
  Vec3 f = Vec3::Zero(), t = Vec3::Zero();
  // Falling along -y: the air streams along +y. Pitching about z.
  add_surface_coupling(p, rho, Vec3(0, V, 0), Vec3(0, 0, omega), f, t);
  CHECK(t[2] * omega < 0);  // the torque opposes the rotation
  // The windward pressure 1/2 rho (V + omega x)^2 less its parts at omega = 0 and V = 0 is
  // rho V omega x (plus omega^2 x^2 on the retreating half, small at omega x / V = 0.015):
  // the torque -rho V omega int x^2 da over the panels.
  double second = 0;
  for (int k = 0; k < p.count; ++k) second += p.area[k] * p.rx[k] * p.rx[k];
  CHECK(std::abs(-t[2] / (rho * V * omega * second) - 1) < 0.02);
  // About pi/16 rho V c^3 omega per unit span, Theodorsen's non-circulatory pitch damping of
  // a plate pivoted at mid-chord (the panels keep ~15/16 of int x^2 da = l c^3 / 12).
  const double theodorsen = M_PI / 16 * rho * V * omega * lx * lx * lx * lz;
  CHECK(-t[2] / theodorsen > 0.35);
  CHECK(-t[2] / theodorsen < 0.45);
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
  Eigen::Vector3d strip, finite, arm;
  REQUIRE(mesh_rotational_lift(m.view(), strip) == "");
  REQUIRE(mesh_body_rotational_lift(m.view(), true, finite, arm) == "");
  // The aerodynamic centres: a quarter of the chord across each axis.
  CHECK(std::abs(arm[0] - W / 4) < 1e-9);
  CHECK(std::abs(arm[2] - L / 4) < 1e-9);
  CHECK(arm[1] == 0);
  CHECK(std::abs(finite[0] / strip[0] - finite_span_factor(L / W)) < 1e-6);
  CHECK(std::abs(finite[2] / strip[2] - finite_span_factor(W / L)) < 1e-6);
  CHECK(finite[1] == 0);
}

namespace {
// Fields that are zero everywhere: only the terms beyond them act.
class NoFields : public CoefficientFields {
 public:
  void eval(const Vec3&, double c[6]) override {
    for (int i = 0; i < 6; ++i) c[i] = 0;
  }
};
}  // namespace

TEST_CASE("rotational lift at its aerodynamic centre: drives a tumbling plate, none broadside") {
  // A 2 x 12 cm strip, normal y, tumbling about its long axis z, the air along the chord x.
  BodyParams body;
  body.inertia = Mat3(Vec3(1.2e-6, 1.22e-6, 2e-8).asDiagonal());  // normal y: largest moment
  body.rotational_lift = Vec3(0, 0, 1e-4);
  body.rotational_lift_arm = Vec3(0, 0, 0.005);
  prepare_body(body);
  NoFields fields;
  State y;
  y.w = Vec3(0, 0, 20);
  for (double sign : {1.0, -1.0}) {
    y.v = Vec3(sign * -1.0, 0, 0);  // moving along -x: the air streams along +x (or the reverse)
    const Loads edge_on = aerodynamic_loads(body, 0, y, Mat3::Identity(), fields);
    CHECK(edge_on.torque[2] * y.w[2] > 0);  // along the rotation: the drive of autorotation
    // 1/2 rho c_R omega k s along z: the lift at a quarter chord, edge-on.
    CHECK(std::abs(edge_on.torque[2] - 0.5 * 1.225 * 1e-4 * 20 * 0.005 * 1.0) < 1e-12);
  }
  y.v = Vec3(0, -1.0, 0);  // broadside: the centre of pressure at the centre
  CHECK(std::abs(aerodynamic_loads(body, 0, y, Mat3::Identity(), fields).torque[2]) < 1e-15);
  body.rotational_lift_arm = Vec3::Zero();  // k = 0: the centred lift, no torque
  prepare_body(body);
  y.v = Vec3(-1.0, 0, 0);
  CHECK(aerodynamic_loads(body, 0, y, Mat3::Identity(), fields).torque.norm() == 0);
}
