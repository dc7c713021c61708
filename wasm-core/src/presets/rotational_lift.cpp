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

struct ChordIntegrals {
  double squared = 0;  // integral of l(s)^2 ds
  double plain = 0;    // integral of l(s) ds: the planform's area
  double span = 0;     // the extent in s
};

// The integrals over s of l(s)^2 and l(s), l(s) the length of the section at s of the union
// of the triangles (s, t) given by their projected corners.
ChordIntegrals chord_integrals(const std::vector<Eigen::Vector2d>& corners, int strips) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Eigen::Vector2d& p : corners) lo = std::min(lo, p[0]), hi = std::max(hi, p[0]);
  const double ds = (hi - lo) / strips;
  if (!(ds > 0)) return {};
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
  double sum = 0, plain = 0;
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
    plain += length;
  }
  return {sum * ds, plain * ds, hi - lo};
}

// The strip integrals about the two largest principal axes (about e_1, e_2, e_3; 0 about the
// plane's normal), and the thickness across the plane.
std::string principal_strips(const MeshView& mesh, bool thin, int strips, Eigen::Matrix3d& q,
                             ChordIntegrals out[3], double& thickness) {
  if (strips < 1) return "strips must be >= 1";
  Eigen::Vector3d semi;
  const std::string error = equivalent_ellipsoid(mesh, thin, q, semi);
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
  for (int i = 0; i < 3; ++i) out[i] = {};
  out[order[0]] = chord_integrals(along_u, strips);
  out[order[1]] = chord_integrals(along_w, strips);
  // The extent of the vertices across the plane (a thin shell's depth, a solid's thickness).
  const Eigen::Vector3d n = q.col(order[2]);
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < mesh.n_vertices; ++i) {
    const double x = n.dot(mesh.vertex(i));
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  thickness = hi - lo;
  return "";
}
}  // namespace

std::string mesh_rotational_lift(const MeshView& mesh, Eigen::Vector3d& c, int strips) {
  Eigen::Matrix3d q;
  ChordIntegrals about[3];
  double thickness = 0;
  const std::string error = principal_strips(mesh, true, strips, q, about, thickness);
  if (!error.empty()) return error;
  Eigen::Vector3d principal;  // about e_1, e_2, e_3
  for (int i = 0; i < 3; ++i) principal[i] = kRotationalLiftConstant * about[i].squared;
  c = (q * principal.asDiagonal() * q.transpose()).diagonal();
  return "";
}

double finite_span_factor(double aspect_ratio) {
  if (!(aspect_ratio > 0)) return 0;
  return aspect_ratio / (2 + std::sqrt(aspect_ratio * aspect_ratio + 4));
}

double thickness_factor(double thickness, double chord) {
  if (!(chord > 0)) return 0;
  return std::max(0.0, 1 - thickness / chord);
}

std::string mesh_body_rotational_lift(const MeshView& mesh, bool thin, Eigen::Vector3d& c,
                                      Eigen::Vector3d& arm, int strips) {
  Eigen::Matrix3d q;
  ChordIntegrals about[3];
  double thickness = 0;
  const std::string error = principal_strips(mesh, thin, strips, q, about, thickness);
  if (!error.empty()) return error;
  Eigen::Vector3d principal = Eigen::Vector3d::Zero(), quarter = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const ChordIntegrals& s = about[i];
    if (!(s.plain > 0)) continue;
    const double aspect = s.span * s.span / s.plain;  // b^2 / S, the span along axis i
    const double mean_chord = s.plain / s.span;
    principal[i] = kRotationalLiftConstant * s.squared * finite_span_factor(aspect) *
                   thickness_factor(thickness, mean_chord);
    if (principal[i] > 0) quarter[i] = 0.25 * mean_chord;
  }
  c = (q * principal.asDiagonal() * q.transpose()).diagonal();
  arm = (q * quarter.asDiagonal() * q.transpose()).diagonal();
  return "";
}

}  // namespace hedgehog
