// The surface panels of a mesh (maths and choices in surface_panels.h).
#include "presets/surface_panels.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <Eigen/Geometry>

#include "presets/added_mass.h"
#include "sim/surface_loads.h"

namespace hedgehog {

namespace {
struct FaceElement {
  double area;
  Eigen::Vector3d normal, centroid;
};

using Group = std::vector<int>;  // indices into the faces

Eigen::Vector3d group_normal(const std::vector<FaceElement>& faces, const Group& g) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int f : g) n += faces[f].area * faces[f].normal;
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : faces[g.front()].normal;
}

// The group's longest in-plane direction (across its mean normal) and its spread a L^2.
double group_spread(const std::vector<FaceElement>& faces, const Group& g,
                    const Eigen::Matrix3d& axes, Eigen::Vector3d& along) {
  const Eigen::Vector3d n = group_normal(faces, g);
  double best = -1, area = 0;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d e = axes.col(i) - axes.col(i).dot(n) * n;
    if (e.norm() < 0.3) continue;  // nearly the normal itself
    e.normalize();
    double lo = INFINITY, hi = -INFINITY;
    for (int f : g) {
      const double x = e.dot(faces[f].centroid);
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
    if (hi - lo > best) best = hi - lo, along = e;
  }
  for (int f : g) area += faces[f].area;
  return best < 0 ? 0 : area * best * best;
}
}  // namespace

std::string mesh_surface_panels(const MeshView& mesh, bool closed, double* rows, int& count) {
  count = 0;
  std::string error = validate_mesh(mesh);
  if (!error.empty()) return error;
  int orientation = 1;
  if (closed) {
    error = solid_orientation(mesh, orientation);
    if (!error.empty()) return error;
  }
  Eigen::Matrix3d axes;
  Eigen::Vector3d semi;
  error = equivalent_ellipsoid(mesh, !closed, axes, semi);
  if (!error.empty()) return error;
  int thinnest = 0;
  for (int i = 1; i < 3; ++i)
    if (semi[i] < semi[thinnest]) thinnest = i;
  const Eigen::Vector3d plane_normal = axes.col(thinnest);

  std::vector<FaceElement> faces;
  faces.reserve(mesh.n_tris);
  for (int f = 0; f < mesh.n_tris; ++f) {
    Eigen::Vector3d a, b, c;
    mesh.corners(f, a, b, c);
    const Eigen::Vector3d av = 0.5 * (b - a).cross(c - a);
    const double area = av.norm();
    if (!(area > 0)) continue;
    Eigen::Vector3d n = orientation * av / area;
    if (!closed && n.dot(plane_normal) < 0) n = -n;
    faces.push_back({area, n, (a + b + c) / 3.0});
  }
  if (faces.empty()) return "mesh is degenerate: its total area is zero";

  std::vector<Group> groups;
  if (closed) {
    Group by_direction[6];
    for (int f = 0; f < int(faces.size()); ++f) {
      int best = 0;
      double best_dot = -INFINITY;
      for (int i = 0; i < 3; ++i) {
        const double d = faces[f].normal.dot(axes.col(i));
        if (d > best_dot) best_dot = d, best = 2 * i;
        if (-d > best_dot) best_dot = -d, best = 2 * i + 1;
      }
      by_direction[best].push_back(f);
    }
    for (Group& g : by_direction)
      if (!g.empty()) groups.push_back(std::move(g));
  } else {
    Group all(faces.size());
    std::iota(all.begin(), all.end(), 0);
    groups.push_back(std::move(all));
  }
  while (int(groups.size()) < kMaxSurfacePanels) {
    int widest = -1;
    double widest_spread = 0;
    Eigen::Vector3d widest_along = Eigen::Vector3d::Zero();
    for (int i = 0; i < int(groups.size()); ++i) {
      if (groups[i].size() < 2) continue;
      Eigen::Vector3d along;
      const double spread = group_spread(faces, groups[i], axes, along);
      if (spread > widest_spread) widest_spread = spread, widest = i, widest_along = along;
    }
    if (widest < 0) break;
    Group& g = groups[widest];
    std::sort(g.begin(), g.end(), [&](int a, int b) {
      return widest_along.dot(faces[a].centroid) < widest_along.dot(faces[b].centroid);
    });
    double total = 0, run = 0;
    for (int f : g) total += faces[f].area;
    std::size_t cut = 1;
    for (; cut < g.size(); ++cut) {
      run += faces[g[cut - 1]].area;
      if (run >= 0.5 * total) break;
    }
    cut = std::clamp<std::size_t>(cut, 1, g.size() - 1);
    Group upper(g.begin() + long(cut), g.end());
    g.resize(cut);
    groups.push_back(std::move(upper));
  }
  for (const Group& g : groups) {
    double area = 0;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int f : g) area += faces[f].area, centroid += faces[f].area * faces[f].centroid;
    centroid /= area;
    const Eigen::Vector3d n = group_normal(faces, g);
    double* row = rows + 6 * count;
    for (int i = 0; i < 3; ++i) row[i] = centroid[i], row[3 + i] = area * n[i];
    ++count;
  }
  return "";
}

}  // namespace hedgehog
