// Cube-map table of extreme vertices for fast extents (see extent.h).
#include "presets/extent.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hedgehog {

namespace {
// The cube-map face of direction u (axis k = largest |u_k|, face 2k or 2k+1 by its sign) and
// its coordinates p = u_k1 / |u_k|, q = u_k2 / |u_k| in [-1, 1], k1, k2 the next axes.
void cube_coordinates(const Eigen::Vector3d& u, int& face, double& p, double& q) {
  int k = 0;
  if (std::abs(u[1]) > std::abs(u[k])) k = 1;
  if (std::abs(u[2]) > std::abs(u[k])) k = 2;
  const double m = std::abs(u[k]);
  face = 2 * k + (u[k] < 0 ? 1 : 0);
  p = u[(k + 1) % 3] / m;
  q = u[(k + 2) % 3] / m;
}

Eigen::Vector3d node_direction(int face, double p, double q) {
  const int k = face / 2;
  Eigen::Vector3d u;
  u[k] = (face % 2) ? -1.0 : 1.0;
  u[(k + 1) % 3] = p;
  u[(k + 2) % 3] = q;
  return u.normalized();
}
}  // namespace

ExtentTable::ExtentTable(const MeshView& mesh, int resolution) : n_(resolution) {
  vertices_.reserve(mesh.n_vertices);
  for (int i = 0; i < mesh.n_vertices; ++i) vertices_.push_back(mesh.vertex(i));
  const int nodes = 6 * (n_ + 1) * (n_ + 1);
  max_index_.assign(nodes, 0);
  min_index_.assign(nodes, 0);
  for (int face = 0; face < 6; ++face)
    for (int i = 0; i <= n_; ++i)
      for (int j = 0; j <= n_; ++j) {
        const Eigen::Vector3d u = node_direction(face, -1.0 + 2.0 * i / n_, -1.0 + 2.0 * j / n_);
        double hi = -std::numeric_limits<double>::infinity(), lo = -hi;
        int arg_hi = 0, arg_lo = 0;
        for (int v = 0; v < int(vertices_.size()); ++v) {
          const double x = vertices_[v].dot(u);
          if (x > hi) hi = x, arg_hi = v;
          if (x < lo) lo = x, arg_lo = v;
        }
        max_index_[node(face, i, j)] = arg_hi;
        min_index_[node(face, i, j)] = arg_lo;
      }
}

double ExtentTable::extent(const Eigen::Vector3d& t) const {
  if (t.squaredNorm() == 0) return 0;
  int face;
  double p, q;
  cube_coordinates(t, face, p, q);
  const int i = std::clamp(int(std::floor((p + 1) * 0.5 * n_)), 0, n_ - 1);
  const int j = std::clamp(int(std::floor((q + 1) * 0.5 * n_)), 0, n_ - 1);
  double hi = -std::numeric_limits<double>::infinity(), lo = -hi;
  for (int di = 0; di <= 1; ++di)
    for (int dj = 0; dj <= 1; ++dj) {
      const int k = node(face, i + di, j + dj);
      hi = std::max(hi, vertices_[max_index_[k]].dot(t));
      lo = std::min(lo, vertices_[min_index_[k]].dot(t));
    }
  return hi - lo;
}

double ExtentTable::extent_brute_force(const Eigen::Vector3d& t) const {
  if (t.squaredNorm() == 0) return 0;
  double hi = -std::numeric_limits<double>::infinity(), lo = -hi;
  for (const Eigen::Vector3d& v : vertices_) {
    hi = std::max(hi, v.dot(t));
    lo = std::min(lo, v.dot(t));
  }
  return hi - lo;
}

}  // namespace hedgehog
