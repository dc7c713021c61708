// Mesh validation and the closed-solid orientation test (see mesh.h for the maths).
#include "presets/mesh.h"

#include <cmath>

#include <Eigen/Geometry>

namespace hedgehog {

std::string validate_mesh(const MeshView& mesh) {
  if (mesh.n_tris < 1) return "mesh has no triangles";
  if (mesh.n_vertices < 3) return "mesh has fewer than 3 vertices";
  if (!mesh.triangles || !mesh.vertices) return "null vertex or triangle array";
  for (long i = 0; i < 3L * mesh.n_vertices; ++i)
    if (!std::isfinite(mesh.vertices[i]))
      return "vertex " + std::to_string(i / 3) + " has a non-finite coordinate";
  for (long i = 0; i < 3L * mesh.n_tris; ++i) {
    const int v = mesh.triangles[i];
    if (v < 0 || v >= mesh.n_vertices)
      return "triangle " + std::to_string(i / 3) + " has vertex index " + std::to_string(v) +
             " out of range 0.." + std::to_string(mesh.n_vertices - 1);
  }
  return "";
}

Eigen::Vector3d vertex_mean(const MeshView& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < mesh.n_vertices; ++i) sum += mesh.vertex(i);
  return sum / mesh.n_vertices;
}

double bounding_diagonal(const MeshView& mesh) {
  Eigen::Vector3d lo = mesh.vertex(0), hi = lo;
  for (int i = 1; i < mesh.n_vertices; ++i) {
    lo = lo.cwiseMin(mesh.vertex(i));
    hi = hi.cwiseMax(mesh.vertex(i));
  }
  return (hi - lo).norm();
}

std::string solid_orientation(const MeshView& mesh, int& orientation) {
  const Eigen::Vector3d o = vertex_mean(mesh);
  Eigen::Vector3d area_sum = Eigen::Vector3d::Zero();
  double area_total = 0, volume = 0;
  for (int f = 0; f < mesh.n_tris; ++f) {
    Eigen::Vector3d a, b, c;
    mesh.corners(f, a, b, c);
    a -= o;
    b -= o;
    c -= o;
    const Eigen::Vector3d area = 0.5 * (b - a).cross(c - a);
    area_sum += area;
    area_total += area.norm();
    volume += a.dot(b.cross(c)) / 6.0;
  }
  const double size = bounding_diagonal(mesh);
  if (!(area_total > 1e-12 * size * size)) return "mesh is degenerate: its total area is zero";
  if (area_sum.norm() > kClosedTolerance * area_total)
    return "solid mesh is not closed: its face area vectors do not sum to zero (a hole, a "
           "flipped face or unshared vertices along a seam)";
  if (!(std::abs(volume) > 1e-12 * size * size * size))
    return "solid mesh is degenerate: it encloses no volume";
  orientation = volume > 0 ? 1 : -1;
  return "";
}

}  // namespace hedgehog
