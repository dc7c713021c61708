// A triangle mesh as the C API hands it over (row-major vertex coordinates and vertex-index
// triples, not copied), and its validation.
//
// Maths: nothing beyond the per-triangle quantities every other file uses, computed from the
// vertices a, b, c in the order given:
//   area vector  A = (b - a) x (c - a) / 2   (its direction is the face normal, right-hand
//                                             rule on the winding a -> b -> c),
//   area         |A|,  unit normal n = A / |A|,  centroid r = (a + b + c) / 3.
// For a closed, consistently wound surface the area vectors sum to zero (for any vertex
// positions: it is the divergence theorem applied to a constant field), and the winding is
// "outward" when the enclosed signed volume  V = sum_f a . (b x c) / 6  is positive.
#pragma once

#include <string>

#include <Eigen/Core>

namespace hedgehog {

struct MeshView {
  const double* vertices = nullptr;  // n_vertices x 3
  int n_vertices = 0;
  const int* triangles = nullptr;    // n_tris x 3
  int n_tris = 0;

  Eigen::Vector3d vertex(int i) const {
    return Eigen::Vector3d(vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2]);
  }
  // The three corners of triangle f.
  void corners(int f, Eigen::Vector3d& a, Eigen::Vector3d& b, Eigen::Vector3d& c) const {
    a = vertex(triangles[3 * f]);
    b = vertex(triangles[3 * f + 1]);
    c = vertex(triangles[3 * f + 2]);
  }
};

// Checks the arrays: at least one triangle and one vertex, every index in range, every
// coordinate finite. Returns "" when the mesh is usable, else a message for the user.
std::string validate_mesh(const MeshView& mesh);

// The mean of the vertices: a reference point near the mesh, used to keep the moment sums
// well conditioned for meshes far from the origin.
Eigen::Vector3d vertex_mean(const MeshView& mesh);

// Length of the bounding-box diagonal (the mesh's size scale, for relative tolerances).
double bounding_diagonal(const MeshView& mesh);

// For a mesh meant as a closed solid: "" and orientation = +1 (outward winding) or -1
// (inside-out: every normal must be flipped), else a message (open surface, or no volume).
// The surface counts as closed when |sum of area vectors| <= kClosedTolerance * sum of areas.
constexpr double kClosedTolerance = 1e-6;
std::string solid_orientation(const MeshView& mesh, int& orientation);

}  // namespace hedgehog
