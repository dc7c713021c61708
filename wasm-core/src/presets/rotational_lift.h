// The rotational-lift coefficients of a thin shape from its mesh (model.md, "Beyond OmniAD";
// Andersen, Pesavento & Wang 2005):
//   c_R,i = C_R integral l_i(s)^2 ds,  C_R = pi,
// l_i(s) the body's chord perpendicular to axis i at position s along it, within the plane
// of its two largest principal extents; 0 about the axis normal to that plane.
// How l is measured on an arbitrary mesh:
//   1. the principal axes e_1, e_2, e_3 and semi-axes of the equivalent ellipsoid
//      (added_mass.h, thin); the plane is spanned by the two axes of largest extent, u and w,
//      and n = u x w is its normal;
//   2. every triangle is projected onto the plane, (u . p, w . p);
//   3. for the lift about u, the range of u . p is cut into kStrips strips of width ds; at
//      each strip's centre s the line u . p = s crosses each projected triangle in an
//      interval of w . p, and l_u(s) is the length of the union of those intervals (so
//      overlapping triangles count once and holes are left out); integral l_u^2 ds is the
//      midpoint sum of l_u(s)^2 ds (relative error about (ds / extent)^2 / 2 for an
//      ellipse, 5e-7 at 1024 strips); the same with u and w exchanged for the lift about w;
//   4. the coefficients about (u, w, n) are (c_u, c_w, 0), a diagonal tensor
//      C = Q diag(.) Q^T in the body frame; the model keeps one coefficient per body axis
//      (c_R o omega), so the estimate is C's diagonal, exact where the principal axes are the
//      body axes (every preset), the closest per-axis form otherwise.
// Check: an elliptic plate with semi-axes a (x) and b (z), normal y, has
//   c_R = pi 16/3 (a b^2, 0, a^2 b).
#pragma once

#include <string>

#include <Eigen/Core>

#include "presets/mesh.h"

namespace hedgehog {

constexpr double kRotationalLiftConstant = 3.14159265358979323846;  // C_R = pi
constexpr int kLiftStrips = 1024;

// "" and c (m^3, per body axis), or a message (invalid or degenerate mesh).
std::string mesh_rotational_lift(const MeshView& mesh, Eigen::Vector3d& c,
                                 int strips = kLiftStrips);

// The lift of a finite wing: the lifting-line slope of Helmbold (1942), as a fraction of the
// 2-D one, for the aspect ratio AR = b^2 / S (-> 1 as AR -> infinity; 0.29 for a disk):
//   kappa(AR) = AR / (2 + sqrt(AR^2 + 4)).
double finite_span_factor(double aspect_ratio);
// The share of a plate's circulation a thick body keeps: 1 - h / c, 0 from h >= c (a body
// as thick as its chord, a ball or a cube or a deep cup, sheds no bound vortex of rotation).
double thickness_factor(double thickness, double chord);

// The default c_R of a design (docs/physics.md, "Rotational lift of a finite body"): the
// strip integral about each of the two largest principal axes i, times kappa(b_i^2 / S_i)
// with b_i the extent along axis i and S_i = integral l_i ds the planform's area, times
// thickness_factor(h, S_i / b_i) with h the extent across the plane (thin: the depth of
// a curved shell). thin: the principal axes of area (else of volume) as in added_mass.h.
// arm: the lift's aerodynamic centre per body axis (sim/loads.h), a quarter of the mean
// chord S_i / b_i (0 where c_R is 0), taken to the body axes as c is.
std::string mesh_body_rotational_lift(const MeshView& mesh, bool thin, Eigen::Vector3d& c,
                                      Eigen::Vector3d& arm, int strips = kLiftStrips);

}  // namespace hedgehog
