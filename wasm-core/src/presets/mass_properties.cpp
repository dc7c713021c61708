// Exact mass properties of thin shells and closed solids (formulas in mass_properties.h).
#include "presets/mass_properties.h"

#include <cmath>

#include <Eigen/Geometry>

namespace hedgehog {

namespace {
// sum_v v v^T + s s^T for the corners a, b, c.
Eigen::Matrix3d corner_moment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              const Eigen::Vector3d& c) {
  const Eigen::Vector3d s = a + b + c;
  return a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose();
}
}  // namespace

std::string mass_properties(const MeshView& mesh, bool thin, double density,
                            MassProperties& out) {
  if (!std::isfinite(density) || density <= 0)
    return std::string(thin ? "areal density" : "density") + " must be positive and finite";
  std::string error = validate_mesh(mesh);
  if (!error.empty()) return error;
  int orientation = 1;
  if (!thin) {
    error = solid_orientation(mesh, orientation);
    if (!error.empty()) return error;
  }

  const Eigen::Vector3d o = vertex_mean(mesh);
  double measure = 0;  // area (thin) or signed volume (solid)
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (int f = 0; f < mesh.n_tris; ++f) {
    Eigen::Vector3d a, b, c;
    mesh.corners(f, a, b, c);
    a -= o;
    b -= o;
    c -= o;
    if (thin) {
      const double area = 0.5 * (b - a).cross(c - a).norm();
      measure += area;
      first += area * (a + b + c) / 3.0;
      second += area / 12.0 * corner_moment(a, b, c);
    } else {
      const double volume = a.dot(b.cross(c)) / 6.0;
      measure += volume;
      first += volume * (a + b + c) / 4.0;
      second += volume / 20.0 * corner_moment(a, b, c);
    }
  }
  measure *= orientation;
  first *= orientation;
  second *= orientation;

  const double size = bounding_diagonal(mesh);
  if (thin && !(measure > 1e-12 * size * size))
    return "mesh is degenerate: its total area is zero";
  if (!thin && !(measure > 1e-12 * size * size * size))
    return "solid mesh is degenerate: it encloses no volume";

  const Eigen::Vector3d centre = first / measure;  // relative to o
  Eigen::Matrix3d s = density * (second - measure * centre * centre.transpose());
  s = 0.5 * (s + s.transpose()).eval();
  out.mass = density * measure;
  out.com = o + centre;
  out.inertia = s.trace() * Eigen::Matrix3d::Identity() - s;
  if (!std::isfinite(out.mass) || !out.com.allFinite() || !out.inertia.allFinite())
    return "mass properties are not finite (density or coordinates too large)";
  return "";
}

}  // namespace hedgehog
