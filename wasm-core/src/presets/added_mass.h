// Added mass of a body from its mesh: the equivalent ellipsoid of model.md ("Beyond OmniAD").
//
// Ellipsoid with semi-axes a_1, a_2, a_3 along its own axes (Lamb, Hydrodynamics, section
// 114-115), fluid density rho, V_e = 4/3 pi a_1 a_2 a_3, (i, j, k) cyclic:
//   alpha_i = 2/3 a_1 a_2 a_3 R_D(a_j^2, a_k^2, a_i^2)   (carlson.h; sum_i alpha_i = 2),
//   A_i = rho V_e alpha_i / (2 - alpha_i),
//   B_i = rho V_e / 5 (a_j^2 - a_k^2)^2 (alpha_k - alpha_j)
//         / (2 (a_j^2 - a_k^2) + (a_j^2 + a_k^2)(alpha_j - alpha_k)),  0 where a_j = a_k.
//   Checks: a sphere has A = 1/2 rho V_e, B = 0; a thin disk of radius r, A_n = 8/3 rho r^3
//   and B_diameter = 16/45 rho r^5 (the limit a_n -> 0).
// From a mesh: the principal axes e_i of its second moments of area (thin) or of volume
// (solid; mass_properties.h with density 1, whose inertia shares the principal axes), the
// semi-axes a_i = half the extent of the vertices along e_i (thin shells: at least 1e-3 of
// the largest), and the tensors rotated back to the body frame:
//   A_body = Q diag(A_i) Q^T, B_body = Q diag(B_i) Q^T,  Q = [e_1 e_2 e_3].
#pragma once

#include <string>

#include <Eigen/Core>

#include "presets/mesh.h"

namespace hedgehog {

struct AddedMass {
  Eigen::Matrix3d translational = Eigen::Matrix3d::Zero();  // A, kg
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();     // B, kg m^2
};

// Diagonals of A and B for an ellipsoid with these semi-axes (all > 0) along its axes.
void ellipsoid_added_mass(const Eigen::Vector3d& semi_axes, double density,
                          Eigen::Vector3d& translational, Eigen::Vector3d& rotational);

// The principal axes (columns, right-handed) and semi-axes of the mesh's equivalent
// ellipsoid, thin shells floored at 1e-3 of the largest. "" or a message.
std::string equivalent_ellipsoid(const MeshView& mesh, bool thin, Eigen::Matrix3d& axes,
                                 Eigen::Vector3d& semi_axes);

// "" and out, or a message (invalid mesh, density not finite and >= 0).
std::string mesh_added_mass(const MeshView& mesh, bool thin, double density, AddedMass& out);

}  // namespace hedgehog
