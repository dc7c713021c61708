// Mass, centre of mass and inertia tensor of a triangle mesh, by exact integration.
//
// Maths. Moments are taken about a reference point o (the vertex mean; the results do not
// depend on it, it only keeps the sums well conditioned), x = position - o.
//
// Thin shell, areal density rho_A. For a triangle with corners a, b, c (relative to o),
// area a_f = |(b - a) x (c - a)| / 2:
//   integral of 1      over the triangle = a_f
//   integral of x      over the triangle = a_f (a + b + c) / 3
//   integral of x x^T  over the triangle = a_f / 12 (sum_v v v^T + s s^T),
//                                          v in {a, b, c}, s = a + b + c.
// (Exact: x is linear in the barycentric coordinates, whose moments over the standard
// triangle are E[l_i l_j] = (1 + delta_ij) / 12.)
//
// Closed solid, volume density rho. The solid is the sum of the signed tetrahedra (o, a, b,
// c) over its faces; with V_f = a . (b x c) / 6 (positive for outward winding):
//   integral of 1      over the tetrahedron = V_f
//   integral of x      over the tetrahedron = V_f (a + b + c) / 4
//   integral of x x^T  over the tetrahedron = V_f / 20 (sum_v v v^T + s s^T),
//                                             v in {a, b, c}, s = a + b + c
// (the general tetrahedron formula V/20 (sum of the 4 corners' v v^T + s s^T) with the
// corner o at zero). Parts of space outside the solid cancel between faces, so the sums are
// exact for any closed, consistently wound surface. An inside-out mesh (total V < 0) is
// accepted: every integral changes sign together, so the sums are negated.
//
// Then, with mass m = rho * (integral of 1), first moment h = rho * (integral of x) and
// second moment S_o = rho * (integral of x x^T):
//   centre of mass  c = o + h / m,
//   second moment about the centre of mass  S = S_o - m (h/m)(h/m)^T,
//   inertia about the centre of mass  I = tr(S) 1 - S.
#pragma once

#include <string>

#include <Eigen/Core>

#include "presets/mesh.h"

namespace hedgehog {

struct MassProperties {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about com
};

// thin: areal density (kg/m^2) over the surface; else volume density (kg/m^3) of the closed
// solid. Returns "" on success, else the reason (mesh invalid, degenerate, not closed,
// density not positive and finite). The mesh is validated here.
std::string mass_properties(const MeshView& mesh, bool thin, double density,
                            MassProperties& out);

}  // namespace hedgehog
