// The equivalent-ellipsoid added mass (maths in added_mass.h).
#include "presets/added_mass.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "presets/carlson.h"
#include "presets/mass_properties.h"

namespace hedgehog {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kThinFloor = 1e-3;  // thin shells: semi-axes at least this x the largest
}  // namespace

void ellipsoid_added_mass(const Eigen::Vector3d& a, double density,
                          Eigen::Vector3d& translational, Eigen::Vector3d& rotational) {
  const double product = a[0] * a[1] * a[2];
  const double volume = 4.0 / 3 * kPi * product;
  Eigen::Vector3d alpha;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    alpha[i] = 2.0 / 3 * product * carlson_rd(a[j] * a[j], a[k] * a[k], a[i] * a[i]);
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    translational[i] = density * volume * alpha[i] / (2 - alpha[i]);
    const double dj = a[j] * a[j], dk = a[k] * a[k], diff = dj - dk;
    rotational[i] = diff == 0 ? 0.0
                              : density * volume / 5 * diff * diff * (alpha[k] - alpha[j]) /
                                    (2 * diff + (dj + dk) * (alpha[j] - alpha[k]));
  }
}

std::string equivalent_ellipsoid(const MeshView& mesh, bool thin, Eigen::Matrix3d& axes,
                                 Eigen::Vector3d& semi_axes) {
  MassProperties unit;
  const std::string error = mass_properties(mesh, thin, 1.0, unit);
  if (!error.empty()) return error;
  // The inertia tr(S) 1 - S has the eigenvectors of the second moment S.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(unit.inertia);
  axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  for (int i = 0; i < 3; ++i) {
    double lo = INFINITY, hi = -INFINITY;
    for (int v = 0; v < mesh.n_vertices; ++v) {
      const double s = mesh.vertex(v).dot(axes.col(i));
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    semi_axes[i] = 0.5 * (hi - lo);
  }
  if (thin) semi_axes = semi_axes.cwiseMax(kThinFloor * semi_axes.maxCoeff());
  if (!(semi_axes.minCoeff() > 0)) return "mesh is degenerate: no extent along a principal axis";
  return "";
}

std::string mesh_added_mass(const MeshView& mesh, bool thin, double density, AddedMass& out) {
  if (!std::isfinite(density) || density < 0) return "density must be finite and >= 0";
  Eigen::Matrix3d q;
  Eigen::Vector3d a, ta, ra;
  const std::string error = equivalent_ellipsoid(mesh, thin, q, a);
  if (!error.empty()) return error;
  ellipsoid_added_mass(a, density, ta, ra);
  out.translational = q * ta.asDiagonal() * q.transpose();
  out.rotational = q * ra.asDiagonal() * q.transpose();
  // Symmetric exactly (the products above are symmetric to rounding only).
  out.translational = (0.5 * (out.translational + out.translational.transpose())).eval();
  out.rotational = (0.5 * (out.rotational + out.rotational.transpose())).eval();
  return "";
}

}  // namespace hedgehog
