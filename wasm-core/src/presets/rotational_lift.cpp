// Strip integral of the squared chord for the rotational lift (maths in rotational_lift.h).
#include "presets/rotational_lift.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "presets/added_mass.h"

namespace hedgehog {

namespace {
using Interval = std::pair<double, double>;

// integral over s of l(s)^2, l(s) the length of the section at s of the union of the
// triangles (s, t) given by their projected corners.
double squared_chord_integral(const std::vector<Eigen::Vector2d>& corners, int strips) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Eigen::Vector2d& p : corners) lo = std::min(lo, p[0]), hi = std::max(hi, p[0]);
  const double ds = (hi - lo) / strips;
  if (!(ds > 0)) return 0;
  std::vector<std::vector<Interval>> sections(strips);
  for (std::size_t f = 0; f + 2 < corners.size(); f += 3) {
    const Eigen::Vector2d* p = &corners[f];
    const double s0 = std::min({p[0][0], p[1][0], p[2][0]});
    const double s1 = std::max({p[0][0], p[1][0], p[2][0]});
    // Strips whose centre lo + (i + 1/2) ds lies in [s0, s1].
    const int i0 = std::max(0, int(std::ceil((s0 - lo) / ds - 0.5)));
    const int i1 = std::min(strips - 1, int(std::floor((s1 - lo) / ds - 0.5)));
    for (int i = i0; i <= i1; ++i) {
      const double s = lo + (i + 0.5) * ds;
      double t0 = INFINITY, t1 = -INFINITY;
      for (int e = 0; e < 3; ++e) {  // where the edge p_e -> p_e+1 crosses the line
        const Eigen::Vector2d& a = p[e];
        const Eigen::Vector2d& b = p[(e + 1) % 3];
        if ((a[0] - s) * (b[0] - s) > 0 || a[0] == b[0]) continue;
        const double t = a[1] + (b[1] - a[1]) * (s - a[0]) / (b[0] - a[0]);
        t0 = std::min(t0, t), t1 = std::max(t1, t);
      }
      if (t1 > t0) sections[i].push_back({t0, t1});
    }
  }
  double sum = 0;
  for (std::vector<Interval>& section : sections) {
    std::sort(section.begin(), section.end());
    double length = 0, start = -INFINITY, end = -INFINITY;
    for (const Interval& in : section) {
      if (in.first > end) {
        if (end > start) length += end - start;
        start = in.first;
      }
      end = std::max(end, in.second);
    }
    if (end > start) length += end - start;
    sum += length * length;
  }
  return sum * ds;
}
}  // namespace

std::string mesh_rotational_lift(const MeshView& mesh, Eigen::Vector3d& c, int strips) {
  if (strips < 1) return "strips must be >= 1";
  Eigen::Matrix3d q;
  Eigen::Vector3d semi;
  const std::string error = equivalent_ellipsoid(mesh, true, q, semi);
  if (!error.empty()) return error;
  // The two axes of largest extent, u = e_first and w = e_second.
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int i, int j) { return semi[i] > semi[j]; });
  const Eigen::Vector3d u = q.col(order[0]), w = q.col(order[1]);
  std::vector<Eigen::Vector2d> along_u, along_w;  // (s, t) = (u.p, w.p) and (w.p, u.p)
  along_u.reserve(3 * std::size_t(mesh.n_tris));
  along_w.reserve(3 * std::size_t(mesh.n_tris));
  for (int f = 0; f < mesh.n_tris; ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = mesh.vertex(mesh.triangles[3 * f + k]);
      along_u.emplace_back(u.dot(p), w.dot(p));
      along_w.emplace_back(w.dot(p), u.dot(p));
    }
  Eigen::Vector3d principal = Eigen::Vector3d::Zero();  // about e_1, e_2, e_3
  principal[order[0]] = kRotationalLiftConstant * squared_chord_integral(along_u, strips);
  principal[order[1]] = kRotationalLiftConstant * squared_chord_integral(along_w, strips);
  c = (q * principal.asDiagonal() * q.transpose()).diagonal();
  return "";
}

}  // namespace hedgehog
