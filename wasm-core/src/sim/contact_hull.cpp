// The contact hull: support points over Fibonacci directions, then farthest-point sampling
// (see the header).
#include "sim/contact_hull.h"

#include <algorithm>
#include <cmath>

namespace hedgehog {

namespace {

// Direction k of n on the unit sphere (the Fibonacci lattice: even spread, no poles twice).
Vec3 fibonacci_direction(int k, int n) {
  const double golden = M_PI * (3 - std::sqrt(5.0));
  const double y = 1 - (2 * k + 1) / double(n);
  const double r = std::sqrt(std::max(0.0, 1 - y * y));
  const double a = golden * k;
  return Vec3(r * std::cos(a), y, r * std::sin(a));
}

}  // namespace

ContactHull build_contact_hull(const double* vertices, int count, int max_points) {
  ContactHull hull;
  if (!vertices || count <= 0) {
    hull.points.push_back(Vec3::Zero());
    return hull;
  }
  const auto vertex = [&](int i) {
    return Vec3(vertices[3 * i], vertices[3 * i + 1], vertices[3 * i + 2]);
  };
  std::vector<char> on_hull(std::size_t(count), 0);
  for (int k = 0; k < kHullDirections; ++k) {
    const Vec3 d = fibonacci_direction(k, kHullDirections);
    int best = 0;
    double best_dot = -INFINITY;
    for (int i = 0; i < count; ++i) {
      const double s = d.dot(vertex(i));
      if (s > best_dot) best_dot = s, best = i;
    }
    on_hull[std::size_t(best)] = 1;
  }
  std::vector<Vec3> candidates;
  for (int i = 0; i < count; ++i)
    if (on_hull[std::size_t(i)]) candidates.push_back(vertex(i));

  // Farthest-point sampling: distance to the nearest point taken so far.
  const std::size_t n = candidates.size();
  std::vector<double> nearest(n, INFINITY);
  std::size_t next = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (candidates[i].norm() > candidates[next].norm()) next = i;
  const std::size_t take = std::min<std::size_t>(n, std::size_t(std::max(1, max_points)));
  while (hull.points.size() < take) {
    const Vec3 p = candidates[next];
    hull.points.push_back(p);
    hull.radius = std::max(hull.radius, p.norm());
    nearest[next] = -1;  // taken
    std::size_t far = next;
    double far_d = -1;
    for (std::size_t i = 0; i < n; ++i) {
      if (nearest[i] < 0) continue;
      nearest[i] = std::min(nearest[i], (candidates[i] - p).norm());
      if (nearest[i] > far_d) far_d = nearest[i], far = i;
    }
    if (far_d < 0) break;
    next = far;
  }
  return hull;
}

}  // namespace hedgehog
